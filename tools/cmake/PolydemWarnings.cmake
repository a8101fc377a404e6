# Warning flags for every polydem target. No fast-math flags anywhere: they break the determinism
# promise (DESIGN.md §4).
add_library(polydem_warnings INTERFACE)
target_compile_options(polydem_warnings INTERFACE -Wall -Wextra -Wshadow
                       $<$<BOOL:${POLYDEM_WERROR}>:-Werror>)
