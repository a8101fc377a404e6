polydem_unit_tests(interactions polydem::interactions polydem::contact polydem::geometry)
if(TARGET test_interactions)
  # test_pair_forces checks the face–face patch (src/interactions/face_patch.hpp, private).
  target_include_directories(test_interactions PRIVATE ${PROJECT_SOURCE_DIR}/src/interactions)
endif()
