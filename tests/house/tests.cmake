# The house's rules (docs/design.md): no include runs from a room to one on its own floor or
# above (tools/check_house.py), and the check itself finds planted breaks.
add_test(NAME house.rules COMMAND ${NAPPE_PYTHON} ${CMAKE_SOURCE_DIR}/tools/check_house.py ${CMAKE_SOURCE_DIR}/solver)
add_test(NAME house.rules_self_test COMMAND ${NAPPE_PYTHON} ${CMAKE_SOURCE_DIR}/tools/check_house.py --self-test)
set_tests_properties(house.rules house.rules_self_test PROPERTIES LABELS "fast;lint")
