# Warnings for the project's own targets only (not for the headers of dependencies).
add_library(aoctomap_warnings INTERFACE)
target_compile_options(aoctomap_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
