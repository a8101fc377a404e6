polydem_module(contact DEPS polydem::core PRIVATE_DEPS polydem::geometry)
