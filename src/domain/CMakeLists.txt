polydem_module(domain DEPS polydem::core PRIVATE_DEPS METIS::METIS)
