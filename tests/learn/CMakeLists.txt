# Tests of the learning library (core/learn) and the train command.
incontact_add_test(test_learn_hsmm SOURCES test_hsmm_train.cpp LIBS incontact::learn LABELS learn)
incontact_add_test(test_learn_demo_csv SOURCES test_demo_csv.cpp LIBS incontact::learn LABELS learn)
incontact_add_test(test_learn_contact_duration SOURCES test_contact_duration.cpp LIBS incontact::learn LABELS learn)
