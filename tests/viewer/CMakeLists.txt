poise_test(viewer_unit_test SOURCES script_test.cc overlays_test.cc DEPS poise::viewer)
# the `poise` binary under xvfb-run and headless: label viewer
poise_test(viewer_cli_test SOURCES viewer_cli_test.cc DEPS poise::viewer LABELS viewer)
target_compile_definitions(viewer_cli_test PRIVATE POISE_BINARY="$<TARGET_FILE:poise>")
add_dependencies(viewer_cli_test poise)
