# python/: the mmcsim package (ctypes over libmmcsim, numpy), installed beside the library
# (PREFIX/LIBDIR/python3/dist-packages/mmcsim, where it finds ../../../libmmcsim.so.0); its pytest
# tests as the ctest `python`, on a python3 that has numpy and pytest (Debian's python3-numpy,
# python3-pytest: scripts/deps.sh).
set(MMC_PYTHON "" CACHE FILEPATH "python3 with numpy and pytest for the tests of python/ (found when empty)")
if(NOT MMC_PYTHON)
  find_program(MMC_PYTHON_ANY python3)
  foreach(py /usr/bin/python3 ${MMC_PYTHON_ANY})
    if(NOT MMC_PYTHON AND EXISTS ${py})
      execute_process(COMMAND ${py} -c "import numpy, pytest" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
      if(rc EQUAL 0)
        set(MMC_PYTHON ${py})
      endif()
    endif()
  endforeach()
endif()
install(DIRECTORY mmcsim DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages PATTERN __pycache__ EXCLUDE)
if(MMC_SANITIZE)
  # the interpreter is not built with the sanitizers' runtime, which must come first: the plain
  # build runs these tests
  message(STATUS "python: its tests are left out of the sanitizer build")
elseif(MMC_PYTHON)
  add_test(NAME python COMMAND ${MMC_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};MMCSIM_LIB=$<TARGET_FILE:libmmcsim>;MMCSIM=$<TARGET_FILE:mmcsim>;MMC_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
else()
  add_test(NAME python COMMAND sh -c "echo 'python: no python3 with numpy and pytest (scripts/deps.sh installs python3-numpy python3-pytest)'; exit 1")
endif()
