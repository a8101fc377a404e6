polydem_unit_tests(domain polydem::domain)
