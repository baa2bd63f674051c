# ctrlbench tune's engine: a library of its own, so NLopt stays out of the SDK that plugins link.
add_library(ctrlbench_tune STATIC evaluator.cpp optimizer.cpp search_space.cpp training_set.cpp tune_suite.cpp
            tuned_suite.cpp tuning_block.cpp)
target_link_libraries(ctrlbench_tune PUBLIC ctrlbench_framework PRIVATE ${CTRLBENCH_NLOPT} ctrlbench_options)
set_target_properties(ctrlbench_tune PROPERTIES POSITION_INDEPENDENT_CODE ON)
