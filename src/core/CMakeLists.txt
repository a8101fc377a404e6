polydem_module(core DEPS fmt::fmt)
