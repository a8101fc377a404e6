polydem_module(interactions DEPS polydem::core)
