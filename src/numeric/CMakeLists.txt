dynalist_module(numeric dynalist_deck Eigen3::Eigen dynalist_lapack)
