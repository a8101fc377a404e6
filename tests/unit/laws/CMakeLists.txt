polydem_unit_tests(laws polydem::laws)
