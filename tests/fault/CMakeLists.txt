# Fault injection (issue 10): an LD_PRELOAD shim that fails the N-th write/fsync/rename/close,
# and the campaign that runs `wvbi run` under it.
add_library(wvbi_fault_shim MODULE fault_shim.cpp)
target_link_libraries(wvbi_fault_shim PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(wvbi_fault_shim PRIVATE -Wall -Wextra -Werror)
wvbi_add_test(test_write_faults LABELS integration TIMEOUT 900 SOURCES test_write_faults.cpp
  LIBS yaml-cpp)
target_compile_definitions(test_write_faults PRIVATE
  WVBI_FAULT_SHIM="$<TARGET_FILE:wvbi_fault_shim>")
add_dependencies(test_write_faults wvbi wvbi_fault_shim)
# Kill campaign (issue 10): SIGKILL `wvbi run` at 20 seeded random moments, resume each time.
wvbi_add_test(test_kill_campaign LABELS integration TIMEOUT 1200 SOURCES test_kill_campaign.cpp
  LIBS yaml-cpp)
add_dependencies(test_kill_campaign wvbi)
