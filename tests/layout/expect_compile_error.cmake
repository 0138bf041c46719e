# A layer probe that must not compile, and must fail for the reason it was written for:
#
#   cmake -DBUILD_DIR=build -DTARGET=probe_x "-DEXPECT=regex" -P expect_compile_error.cmake
#
# builds TARGET and succeeds only when the build fails and its output matches EXPECT (a
# missing header's name and the compiler's "not found"). A bare WILL_FAIL would pass on any
# compile error at all: a typo in the probe, a broken header below it.
foreach(variable BUILD_DIR TARGET EXPECT)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "expect_compile_error.cmake: -D${variable}=... is missing")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(status EQUAL 0)
  message(FATAL_ERROR "${TARGET} compiled; the layer rules must refuse it")
endif()
if(NOT output MATCHES "${EXPECT}")
  message(FATAL_ERROR "${TARGET} failed to compile, but not with the expected error "
                      "/${EXPECT}/:\n${output}")
endif()
message(STATUS "${TARGET} refused as expected: ${CMAKE_MATCH_0}")
