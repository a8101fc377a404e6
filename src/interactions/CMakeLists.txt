polydem_module(interactions DEPS polydem::core polydem::contact polydem::laws)
