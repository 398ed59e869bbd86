# Man pages (share/man/man1) and the bash completion
# (share/bash-completion/completions/foilx), generated at build time from the
# --help texts of the built foilx by gen.sh: one source, so they cannot drift.
set(_stamp ${CMAKE_CURRENT_BINARY_DIR}/generated.stamp)
add_custom_command(OUTPUT ${_stamp}
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gen.sh $<TARGET_FILE:foilx_cli> ${CMAKE_CURRENT_BINARY_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${_stamp}
  DEPENDS foilx_cli ${CMAKE_CURRENT_SOURCE_DIR}/gen.sh
  COMMENT "man pages and bash completion from foilx --help")
add_custom_target(foilx_man ALL DEPENDS ${_stamp})
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/man1 DESTINATION ${CMAKE_INSTALL_MANDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bash-completion/foilx
  DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
if(BUILD_TESTING)
  add_test(NAME man_pages COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check.sh
    $<TARGET_FILE:foilx_cli> ${CMAKE_CURRENT_BINARY_DIR})
endif()
if(BUILD_TESTING)
  add_test(NAME installed_man COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/installed_check.sh
    ${CMAKE_BINARY_DIR} $<TARGET_FILE:foilx_cli>)
endif()
