polydem_module(sim DEPS polydem::boundaries polydem::interactions polydem::neighbor polydem::geometry polydem::io polydem::scenario polydem::analysis polydem::domain polydem::parallel)
