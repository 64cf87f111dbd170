# The fcdeform library: all the work, no printing, no exits. One target per folder; each links
# only the folders below it (tests/layering checks that the include lines agree):
#   core, fsys  <-  nurbs, mesh  <-  anim (nurbs)  <-  io (mesh, fsys)  <-  deform (anim, mesh)
#   <-  record (fsys)  <-  job (deform, io, record); render (deform, io) and compare (io, record)
#   stand beside job and never include it.

# The description's schema is built into the library, so `fcdeform schema` and validation
# always agree with schemas/animation.schema.json.
set(FCD_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(FCD_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/schemas/animation.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FCD_SCHEMA_FILE})
file(READ ${FCD_SCHEMA_FILE} FCD_SCHEMA_TEXT)
configure_file(anim/schema_text.h.in ${FCD_GENERATED_DIR}/anim/schema_text.h @ONLY)
configure_file(core/version.h.in ${FCD_GENERATED_DIR}/core/version.h @ONLY)

# xxHash is used header-only (XXH_INLINE_ALL); pkg-config finds Debian's libxxhash-dev.
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

foreach(layer core fsys nurbs mesh anim io deform record job render compare)
  add_subdirectory(${layer})
endforeach()

# Everything, for the tests.
add_library(fcdeform_lib INTERFACE)
target_link_libraries(fcdeform_lib INTERFACE fcd_job fcd_render fcd_compare)
