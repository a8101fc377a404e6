polydem_module(bench DEPS polydem::contact polydem::geometry polydem::sim)
