dynalist_module(numeric dynalist_deck Eigen3::Eigen LAPACK::LAPACK)
