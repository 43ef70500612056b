# The web report in headless Chromium (Debian's /usr/bin/chromium, driven
# by playwright-core from npm: deploy/install-deps.sh installs both).
# Screenshots are kept in the build tree as test artifacts.
add_test(NAME report_browser_test
  COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.js
          $<TARGET_FILE:dynderivd> $<TARGET_FILE:dynderiv>
          ${CMAKE_CURRENT_BINARY_DIR}/scratch
          ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
set_tests_properties(report_browser_test PROPERTIES LABELS browser TIMEOUT 300)
