# luz_embed(TARGET <lib> SYMBOL <name> BASE <dir> PREFIX <prefix> FILES <relative paths...>)
# Creates an object library whose generated source embeds the files; editing any of them
# regenerates the source and relinks everything that uses it (a real dependency).
function(luz_embed)
  cmake_parse_arguments(E "" "TARGET;SYMBOL;BASE;PREFIX" "FILES" ${ARGN})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${E_SYMBOL}.cpp")
  set(deps "")
  foreach(f IN LISTS E_FILES)
    list(APPEND deps "${E_BASE}/${f}")
  endforeach()
  string(REPLACE ";" "|" files_arg "${E_FILES}")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${out} -DSYMBOL=${E_SYMBOL} -DBASE=${E_BASE}
            -DPREFIX=${E_PREFIX} "-DFILES=${files_arg}" -P "${PROJECT_SOURCE_DIR}/cmake/embed.cmake"
    DEPENDS ${deps} "${PROJECT_SOURCE_DIR}/cmake/embed.cmake"
    COMMENT "Embedding ${E_SYMBOL}"
    VERBATIM)
  add_library(${E_TARGET} OBJECT "${out}")
  target_include_directories(${E_TARGET} PUBLIC "${PROJECT_SOURCE_DIR}")
endfunction()
