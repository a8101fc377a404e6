polydem_unit_tests(particles polydem::particles)
