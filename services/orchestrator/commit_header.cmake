# Writes OUT, a header defining LANDSIM_COMMIT (the source tree's `git describe --always --dirty`, or "unknown"
# outside a git checkout), at every build, and touches it only when the commit changed (manifest.json's "commit").
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
endif()
file(WRITE "${OUT}.new" "#pragma once\n#define LANDSIM_COMMIT \"${commit}\"\n")
file(COPY_FILE "${OUT}.new" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.new")
