polydem_module(analysis DEPS polydem::core)
