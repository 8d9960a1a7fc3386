# The JSON contract (docs/JSON.md, docs/schema/): every command and kind's --json validated against its
# schema with Debian's python3-jsonschema (scripts/deps.sh installs it); /usr/bin/python3, which has it.
find_program(MMC_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME json_contract COMMAND ${MMC_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/json_contract_test.py
         $<TARGET_FILE:mmcsim> ${CMAKE_SOURCE_DIR})
set_tests_properties(json_contract PROPERTIES TIMEOUT 300)
