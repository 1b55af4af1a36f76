# setFields on a tiny case per solver, its error messages, and the whole replacement of the
# start directory on a rerun.
fieldkit_integration_test(setfields_applications setfields/applications.sh TIMEOUT 120)
fieldkit_integration_test(setfields_bad_input setfields/bad_input.sh TIMEOUT 120)
fieldkit_integration_test(setfields_rerun_replaces_start setfields/rerun.sh TIMEOUT 120)
fieldkit_integration_test(setfields_stl_region_equals_box setfields/stl_region.sh TIMEOUT 120)
