polydem_module(boundaries DEPS polydem::particles polydem::contact)
