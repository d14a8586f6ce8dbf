// SPDX-License-Identifier: MIT
// The header test passes by building: each generated translation unit includes one header.
// Running it reports how many headers were checked.
#include <cstdio>

int main() {
    std::printf("%d headers compile alone\n", SWARMBOT_HEADER_COUNT);
    return 0;
}
