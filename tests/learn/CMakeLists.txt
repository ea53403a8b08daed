# Tests of the learning library (core/learn) and the train command.
incontact_add_test(test_learn_hsmm SOURCES test_hsmm_train.cpp LIBS incontact::learn LABELS learn)
