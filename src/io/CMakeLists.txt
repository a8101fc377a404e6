polydem_module(io DEPS polydem::core tomlplusplus::tomlplusplus)
