# What `cmake --install` puts in place, and the .deb `cpack -G DEB` makes of it (issue 16):
#   bin/fcdeform
#   share/fcdeform/animation.schema.json
#   share/man/man1/fcdeform.1.gz                       (when help2man is found; see below)
#   share/bash-completion/completions/fcdeform
#   share/zsh/vendor-completions/_fcdeform
# The man page and the completions are made at build time from the program itself (`--help`
# of each subcommand, the hidden `fcdeform completions bash|zsh`), so they cannot drift from it.
include(GNUInstallDirs)

install(TARGETS fcdeform RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/schemas/animation.schema.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fcdeform)

# Running the program at build time needs a program that runs here: not when cross-compiling.
if(CMAKE_CROSSCOMPILING)
  message(STATUS "fcdeform: cross-compiling, so no man page or shell completions are made")
  return()
endif()

set(gen ${CMAKE_CURRENT_SOURCE_DIR}/generate.cmake)
foreach(shell bash zsh)
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/completions.${shell}
    COMMAND ${CMAKE_COMMAND} -DWHAT=completions -DSHELL_NAME=${shell}
            -DPROGRAM=$<TARGET_FILE:fcdeform> -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/completions.${shell}
            -P ${gen}
    DEPENDS fcdeform ${gen}
    COMMENT "Making the ${shell} completion script from fcdeform"
    VERBATIM)
endforeach()
set(outputs ${CMAKE_CURRENT_BINARY_DIR}/completions.bash ${CMAKE_CURRENT_BINARY_DIR}/completions.zsh)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/completions.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME fcdeform)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/completions.zsh
        DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions RENAME _fcdeform)

# The man page is optional for a build: a developer's build without help2man still works and
# installs everything else (a message says so). scripts/setup.sh installs help2man, so CI's
# and the demo's builds have it, and tests/package/install_deb.sh fails when the .deb lacks it.
find_program(FCD_HELP2MAN help2man)
find_program(FCD_GZIP gzip)
if(FCD_HELP2MAN)
  set(man ${CMAKE_CURRENT_BINARY_DIR}/fcdeform.1)
  if(FCD_GZIP)
    set(man_installed ${man}.gz)
  else()
    set(man_installed ${man})
  endif()
  add_custom_command(
    OUTPUT ${man_installed}
    COMMAND ${CMAKE_COMMAND} -DWHAT=man -DPROGRAM=$<TARGET_FILE:fcdeform> -DHELP2MAN=${FCD_HELP2MAN}
            -DGZIP=${FCD_GZIP} -DOUTPUT=${man} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
            -P ${gen}
    DEPENDS fcdeform ${gen}
    COMMENT "Making the man page from fcdeform --help with help2man"
    VERBATIM)
  list(APPEND outputs ${man_installed})
  install(FILES ${man_installed} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "fcdeform: help2man not found, so no man page is made or installed "
                 "(scripts/setup.sh installs it)")
endif()
add_custom_target(fcdeform_install_files ALL DEPENDS ${outputs})

# cpack -G DEB (in the build folder): build-*/fcdeform_<version>_<arch>.deb.
set(CPACK_PACKAGE_NAME fcdeform)
set(CPACK_PACKAGE_VENDOR "fcdeform developers")
set(CPACK_PACKAGE_CONTACT "fcdeform maintainers <maintainers@fcdeform.invalid>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Placeholders, said to be so: the project has no public address or maintainer list yet.
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "fcdeform maintainers (placeholder) <maintainers@fcdeform.invalid>")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://fcdeform.invalid/")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The first line is the synopsis. (Setting CPACK_PACKAGE_DESCRIPTION_SUMMARY instead makes
# CMake 3.25's CPack put it in twice.)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "batch mesh deformer driven by keyframed factor curves
fcdeform reads a JSON description of keyframed factor curves (Jin, Bao and Peng,
1996) and a mesh, and writes the deformed mesh at every frame: an OBJ, PLY, OFF,
STL or Draco sequence, or one PC2, MDD or glTF binary file for the shot. Built for
render farms and CI: frame ranges and chunks, resumable runs that never leave a
half-written file, documented exit codes, identical bytes on every machine.")
# The shared libraries' packages (libdraco, OpenMesh, TBB, cairo, ...), from dpkg-shlibdeps.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
