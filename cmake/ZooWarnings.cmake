# zoo_target_warnings(TARGET): the project's one warning set, for every target (libraries, executables,
# tests, benchmarks). ZOO_WARNINGS_AS_ERRORS (the "ci" preset) turns them into errors.
option(ZOO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (the ci preset sets it)" OFF)

set(ZOO_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-unused-parameter)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string at -O3 (GCC bug 105329).
  list(APPEND ZOO_WARNING_FLAGS -Wno-restrict)
endif()

function(zoo_target_warnings target)
  target_compile_options(${target} PRIVATE ${ZOO_WARNING_FLAGS})
  if(ZOO_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# zoo_apply_warnings_everywhere(): zoo_target_warnings on every target built from this source tree (so a new
# test, benchmark or fuzz target gets the warning set without asking). Call it once, after add_subdirectory.
function(zoo_apply_warnings_everywhere)
  set(dirs ${PROJECT_SOURCE_DIR})
  while(dirs)
    list(POP_FRONT dirs dir)
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${subdirs})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
      get_target_property(type ${t} TYPE)
      if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY|MODULE_LIBRARY)$")
        zoo_target_warnings(${t})
      endif()
    endforeach()
  endwhile()
endfunction()
