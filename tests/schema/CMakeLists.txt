# The JSON Schema of the rule-file format (rules/fuzzy-engine.schema.json): every rule file in
# rules/ must validate against it, and a set of broken documents must not. Needs python3 with the
# jsonschema module (Debian: python3-jsonschema); skipped when either is missing.
find_program(FUZZY_PYTHON3_EXECUTABLE NAMES python3 DOC "python3, for the rule-file schema test")

if(NOT FUZZY_PYTHON3_EXECUTABLE)
  message(STATUS "fuzzy tests: python3 was not found, skipping the rule-file schema test")
  return()
endif()

execute_process(
  COMMAND "${FUZZY_PYTHON3_EXECUTABLE}" -c "import jsonschema; jsonschema.Draft202012Validator"
  RESULT_VARIABLE FUZZY_JSONSCHEMA_RESULT
  OUTPUT_QUIET ERROR_QUIET)

if(NOT FUZZY_JSONSCHEMA_RESULT EQUAL 0)
  message(STATUS "fuzzy tests: python3 has no jsonschema module (4.x, apt-get install python3-jsonschema), "
                 "skipping the rule-file schema test")
  return()
endif()

add_test(NAME schema_rule_files
         COMMAND "${FUZZY_PYTHON3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/validate_rule_files.py"
                 --rules-dir "${FUZZY_SOURCE_RULES_DIR}")
