polydem_module(neighbor DEPS polydem::core)
