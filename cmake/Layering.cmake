# The layering DESIGN §3 asks for, checked by `make test` (scripts/check-layering.sh): algorithm libraries
# (services/*/lib) and the geometry library reach no protobuf, gRPC, pqxx or Beast, by include or by link.
# Included from the root CMakeLists after every target exists: the pure libraries are found, not listed, so a new
# service's lib/ is checked without anyone remembering to add it.
# Folders that are pure as a whole (every library built there): geometry, and the survey export writers.
set(vantage_whole_pure_dirs ${PROJECT_SOURCE_DIR}/services/common/geometry ${PROJECT_SOURCE_DIR}/services/mission/export)
set(vantage_pure_dirs ${vantage_whole_pure_dirs})
file(GLOB vantage_service_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/services/*)
foreach(dir ${vantage_service_dirs})
  if(IS_DIRECTORY ${dir}/lib AND EXISTS ${dir}/CMakeLists.txt)
    list(APPEND vantage_pure_dirs ${dir})
  endif()
endforeach()

set(vantage_link_lines "")
foreach(dir ${vantage_pure_dirs})
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(NOT type MATCHES "_LIBRARY$")
      continue()
    endif()
    # In a service folder only the targets built from lib/ alone are algorithm libraries (server/ is not).
    get_target_property(sources ${target} SOURCES)
    set(pure TRUE)
    if(NOT dir IN_LIST vantage_whole_pure_dirs)
      foreach(source ${sources})
        if(IS_ABSOLUTE "${source}")
          file(RELATIVE_PATH source ${dir} ${source})
        endif()
        if(NOT source MATCHES "^lib/")
          set(pure FALSE)
        endif()
      endforeach()
    endif()
    if(pure)
      file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${dir})
      string(APPEND vantage_link_lines "${target}\t${folder}\t$<TARGET_PROPERTY:${target},LINK_LIBRARIES>\n")
    endif()
  endforeach()
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/layering/link_libraries.tsv CONTENT "${vantage_link_lines}")

add_test(NAME layering_check
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-layering.sh ${CMAKE_BINARY_DIR}/layering/link_libraries.tsv)
set_tests_properties(layering_check PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} LABELS unit TIMEOUT 60)
