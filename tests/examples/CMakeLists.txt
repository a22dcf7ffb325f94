# The numbered examples (examples/0N_*.cpp) are built against the library and run; each
# test's expected output is an independent reference, stated beside it.
set(FUZZY_EXAMPLES_DIR "${PROJECT_SOURCE_DIR}/examples")

add_executable(fuzzy_example_02 "${FUZZY_EXAMPLES_DIR}/02_batch_evaluation.cpp")
add_executable(fuzzy_example_03 "${FUZZY_EXAMPLES_DIR}/03_edit_a_rule.cpp")
foreach(example IN ITEMS fuzzy_example_02 fuzzy_example_03)
  target_link_libraries(${example} PRIVATE fuzzy::fuzzy)
  fuzzy_set_warnings(${example})
endforeach()

# Two threads give exactly the row-by-row results (Engine::evaluate_batch's contract).
add_test(NAME example_02_batch_evaluation
  COMMAND fuzzy_example_02 "${FUZZY_SOURCE_RULES_DIR}/collision_avoidance.json")
set_tests_properties(example_02_batch_evaluation PROPERTIES
  PASS_REGULAR_EXPRESSION "10000 rows of 4 inputs on 2 threads; equal to row-by-row evaluation: yes")

# By hand: at d = 1.25, Near and Middle both hold to 0.5. The original rules imply alpha's B
# and M at 0.5 (fuzzy eval: 0.559524); with rule 1 edited both imply M, whose clipped
# triangle (0, 0.5, 1) is symmetric about 0.5, so the centroid is 0.5. beta is unchanged.
add_test(NAME example_03_edit_a_rule
  COMMAND fuzzy_example_03 "${FUZZY_SOURCE_RULES_DIR}/track_keeping.json")
set_tests_properties(example_03_edit_a_rule PROPERTIES
  PASS_REGULAR_EXPRESSION "d = 1.25: alpha 0.559524 -> 0.500000, beta 0.440476 -> 0.440476")
