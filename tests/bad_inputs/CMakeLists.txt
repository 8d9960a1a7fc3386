# The bad-input corpus: every case of cases.tsv run against mmcsim
# (exit code, message fragments, nothing left behind).
add_test(NAME bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_inputs.sh $<TARGET_FILE:mmcsim>)
