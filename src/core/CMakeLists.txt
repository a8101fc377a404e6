polydem_module(core DEPS fmt::fmt Random123::Random123)
