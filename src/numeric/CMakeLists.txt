dynalist_module(numeric dynalist_model Eigen3::Eigen dynalist_lapack)
