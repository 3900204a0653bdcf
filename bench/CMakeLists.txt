# Benchmarks, run by hand (bench/run.sh), never by ctest: see RESULTS.md.
add_executable(gen_worlds gen_worlds.c)

add_executable(bench_parse bench_parse.c)
target_link_libraries(bench_parse PRIVATE vrml_nodes)

add_executable(bench_events bench_events.c)
target_link_libraries(bench_events PRIVATE vrml_nodes)

add_executable(bench_snap bench_snap.c)
target_link_libraries(bench_snap PRIVATE vrml_headless)

add_executable(bench_script bench_script.c)
target_link_libraries(bench_script PRIVATE vrml_nodes)

add_executable(bench_pick bench_pick.c)
target_link_libraries(bench_pick PRIVATE vrml_nodes)

# The player's frame time in a window (bench/play.sh runs it under Xvfb).
add_executable(bench_play bench_play.c)
target_link_libraries(bench_play PRIVATE vrml_snapshot vrml_window)

add_executable(bench_pointer bench_pointer.c)
target_link_libraries(bench_pointer PRIVATE vrml_nodes)

add_executable(bench_moving bench_moving.c)
target_link_libraries(bench_moving PRIVATE vrml_headless)

add_executable(bench_text bench_text.c)
target_link_libraries(bench_text PRIVATE vrml_headless)

add_executable(bench_media bench_media.c)
target_link_libraries(bench_media PRIVATE vrml_nodes)
