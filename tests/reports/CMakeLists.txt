ctrlbench_test(reports_tests report_test.cpp reproduction_test.cpp compare_test.cpp)

add_test(NAME HtmlReport.DefaultSuiteRendersAndLoadsInABrowser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/html_report_test.sh $<TARGET_FILE:ctrlbench>)
set_tests_properties(HtmlReport.DefaultSuiteRendersAndLoadsInABrowser PROPERTIES TIMEOUT 1200 SKIP_RETURN_CODE 77)
