# Runs rclc prompt three ways and checks output and exit status (ctest cannot check a status
# other than 0 directly).
execute_process(COMMAND ${RCLC} prompt --task "bring me the cup"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "rclc prompt --task exited ${status}: ${err}")
endif()
if(NOT out MATCHES "\nTask: bring me the cup\n$")
  message(FATAL_ERROR "the task is not the last line of the prompt:\n${out}")
endif()
if(NOT out MATCHES "### goto x, y, yaw \\(3 arguments\\)")
  message(FATAL_ERROR "the built-in goto entry is missing:\n${out}")
endif()

execute_process(COMMAND ${RCLC} prompt --commands ${PROFILE}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "rclc prompt --commands exited ${status}: ${err}")
endif()
if(NOT out MATCHES "### dock \\(no arguments\\)" OR out MATCHES "set_grip")
  message(FATAL_ERROR "the profile's commands are not the prompt's:\n${out}")
endif()
if(out MATCHES "Task:")
  message(FATAL_ERROR "a prompt without --task has a task:\n${out}")
endif()

file(WRITE ${WORK}/bad_profile.yaml "commands:\n  - name: hop\n    shape: sideways\n")
execute_process(COMMAND ${RCLC} prompt --commands ${WORK}/bad_profile.yaml
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "bad_profile.yaml: commands\\[0\\] \\(hop\\): unknown shape")
  message(FATAL_ERROR "a bad profile gave status ${status} and message: ${err}")
endif()
if(NOT out STREQUAL "")
  message(FATAL_ERROR "a bad profile still printed a prompt:\n${out}")
endif()

execute_process(COMMAND ${RCLC} prompt --commands ${WORK}/no_such_profile.yaml
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 2 OR NOT err MATCHES "cannot read '.*no_such_profile.yaml'")
  message(FATAL_ERROR "a missing profile gave status ${status} and message: ${err}")
endif()
