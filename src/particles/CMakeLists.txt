polydem_module(particles DEPS polydem::core)
