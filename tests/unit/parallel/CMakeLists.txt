polydem_unit_tests(parallel polydem::parallel)
