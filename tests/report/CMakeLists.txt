# Tests of report/ (the quick report: links, figures, the quantity table).
# the report's page in headless chromium keeps its screenshot: build/tests/report/report_screenshot.png
mmc_test(report LIBS mmc_report MMCSIM TIMEOUT 900 LSAN ARGS ${CMAKE_CURRENT_BINARY_DIR}/report_screenshot.png)
mmc_test(report_plot LIBS mmc_report MMCSIM TIMEOUT 120)
