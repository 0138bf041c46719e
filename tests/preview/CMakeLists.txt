# walk-preview's tests: the pure logic directly, and the program itself run the way a
# class or a script runs it (under Xvfb for pictures, without a display for the errors).
find_package(OpenImageIO REQUIRED)

walk_add_test(preview_player_test SOURCES player_test.cpp LIBS walk_preview_logic)
walk_add_test(preview_program_test SOURCES program_test.cpp LIBS OpenImageIO::OpenImageIO)
add_dependencies(preview_program_test walk-preview)
