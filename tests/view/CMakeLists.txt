# Tests of view/: the keys without a window; the window under xvfb-run (skipped, exit 77, without it).
mmc_test(view_keys LIBS mmc_view TIMEOUT 120)
mmc_test(view_window LIBS mmc_render MMCSIM TIMEOUT 300 LSAN)
set_tests_properties(view_window PROPERTIES SKIP_RETURN_CODE 77)
mmc_test(view_mouse LIBS mmc_util MMCSIM TIMEOUT 300)
set_tests_properties(view_mouse PROPERTIES SKIP_RETURN_CODE 77)
