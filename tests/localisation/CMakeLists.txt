# Localisation tests (ctest -L localisation): every update type on constructed observations,
# outliers, kidnap and pick-up, bad input, the ball and obstacle filters, the options.
runswift_add_test(NAME test_localisation LABEL localisation
  SOURCES LocalisationTest.cpp LIBS rs_localisation Boost::program_options)
