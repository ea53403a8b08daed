# The host runtime (port/host): AnySkill, the train driver. Built without the simulator.
if(NOT TARGET incontact_any_skill)
  return()
endif()
# The controller application's skill steps without allocating.
incontact_add_test(test_host_any_skill_no_heap SOURCES test_any_skill_no_heap.cpp
  LIBS incontact_any_skill incontact::port incontact_heap_counter LABELS "host;heap")
target_compile_definitions(test_host_any_skill_no_heap PRIVATE
  INCONTACT_FIXTURE_MODEL="${PROJECT_SOURCE_DIR}/fixtures/models/button.model")
# One skill client and one hold rule for the firmware's SkillController and the host's AnySkill.
incontact_add_test(test_host_skill_client SOURCES test_skill_client.cpp
  LIBS incontact_any_skill incontact::port LABELS host)
target_compile_definitions(test_host_skill_client PRIVATE
  INCONTACT_FIXTURE_MODEL="${PROJECT_SOURCE_DIR}/fixtures/models/button.model")
# host::train_model as a library call (what `incontact train` wraps).
incontact_add_test(test_host_train SOURCES test_train.cpp LIBS incontact_train LABELS "host;golden")
target_compile_definitions(test_host_train PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
# host::evaluate (`incontact evaluate`): leave-one-out on the button fixtures, every figure recomputed.
incontact_add_test(test_host_evaluate SOURCES test_evaluate.cpp LIBS incontact_evaluate LABELS "host;golden")
target_compile_definitions(test_host_evaluate PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The option tables: the docs' option lists and the defaults read back (incontact/host/options.hpp).
incontact_add_test(test_host_options SOURCES test_options.cpp LIBS incontact_train LABELS host)
target_compile_definitions(test_host_options PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}")
