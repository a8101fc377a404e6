polydem_unit_tests(contact polydem::contact polydem::geometry)
# test_overlap_polygon checks the face–face pressure patch's integrals (src/contact, private).
target_include_directories(test_contact PRIVATE ${PROJECT_SOURCE_DIR}/src/contact)
