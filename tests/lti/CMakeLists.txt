ctrlbench_test(lti_tests lti_form_test.cpp discretize_test.cpp realization_test.cpp)
