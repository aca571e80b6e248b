# Localisation tests (ctest -L localisation): every update type on constructed observations,
# outliers, kidnap and pick-up, bad input, the ball and obstacle filters, the options.
runswift_add_test(NAME test_localisation LABEL localisation
  SOURCES LocalisationTest.cpp LIBS rs_localisation Boost::program_options)

# The lockstep scenario test: 40 s of the whole-field tour in the simulator, loose bounds.
add_test(NAME localisation_tour_in_simulator
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tour_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE})
set_tests_properties(localisation_tour_in_simulator PROPERTIES LABELS localisation TIMEOUT 600)
runswift_sanitizer_environment(localisation_tour_in_simulator)
