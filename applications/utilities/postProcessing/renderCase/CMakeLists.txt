# renderCase is a Python program (python3-vtk9, python3-pil; headless under xvfb-run): installed
# beside the compiled applications as platform/bin/renderCase.
add_custom_target(renderCase ALL
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/renderCase.py ${SOFTGRAIN_BIN_DIR}/renderCase
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/renderCase.py
  COMMENT "Installing renderCase")
