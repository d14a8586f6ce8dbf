# SPDX-License-Identifier: MIT
# The host's Catch2 version check (header-only: it does not check the pointer size).
include(/usr/lib/cmake/Catch2/Catch2ConfigVersion.cmake)
