polydem_module(laws DEPS polydem::core)
