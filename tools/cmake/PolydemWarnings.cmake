# Warning flags for every polydem target. No -ffast-math anywhere: it breaks the determinism promise.
add_library(polydem_warnings INTERFACE)
target_compile_options(polydem_warnings INTERFACE -Wall -Wextra -Wshadow
                       $<$<BOOL:${POLYDEM_WERROR}>:-Werror>)
