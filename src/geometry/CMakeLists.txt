polydem_module(geometry DEPS polydem::core Eigen3::Eigen PRIVATE_DEPS Qhull::qhull_r Voro++::Voro++ Random123::Random123)
