# Module unit tests are registered by each module's CMakeLists; shared ones and the integration tests live here.
vantage_unit_test(codec_test vantage_common)
