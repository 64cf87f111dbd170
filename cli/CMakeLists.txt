# The fcdeform program: argument parsing and messages only; the work is in src/.
add_library(fcdeform_cli STATIC
  app.cpp
  cmd_compare.cpp
  cmd_completions.cpp
  cmd_deform.cpp
  cmd_misc.cpp
  cmd_plot.cpp
  cmd_preview.cpp
  description_input.cpp
  log.cpp
  signals.cpp
  suggest.cpp
)
target_include_directories(fcdeform_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcdeform_cli PUBLIC fcd_job fcd_render fcd_compare CLI11::CLI11)

add_executable(fcdeform main.cpp)
target_link_libraries(fcdeform PRIVATE fcdeform_cli)
