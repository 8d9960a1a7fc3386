# Tests of report/ (the quick report: links, figures, the quantity table).
mmc_test(report LIBS mmc_report MMCSIM TIMEOUT 300 LSAN)
mmc_test(report_plot LIBS mmc_report MMCSIM TIMEOUT 120)
