ctrlbench_test(plants_tests zoh_test.cpp bouc_wen_test.cpp linear2_test.cpp integrators_test.cpp sensor_test.cpp
               actuator_test.cpp plant_config_test.cpp)
