// SPDX-License-Identifier: MIT
// A user's CAN message on the s-bot's bus (battery_status.hpp, docs/extending.md):
//
//   user_can_message dbc                       the DBC of the s-bot's protocol plus BATTERY_STATUS
//   user_can_message encode --voltage 7.4 --temperature 31 [--charging]
//                                              one BATTERY_STATUS frame in cansend's ID#DATA form

#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "battery_status.hpp"

int main(int argc, char** argv) {
    CLI::App app{"A user's CAN message: BATTERY_STATUS"};
    app.require_subcommand(1);
    CLI::App* dbc = app.add_subcommand("dbc", "print the DBC of the s-bot's protocol with BATTERY_STATUS");
    CLI::App* encode = app.add_subcommand("encode", "print one BATTERY_STATUS frame as cansend's ID#DATA");
    user::BatteryStatus b;
    encode->add_option("--voltage", b.voltage, "battery voltage, V")->required()->check(CLI::Range(0.0, 16.383));
    encode->add_option("--temperature", b.temperature, "battery temperature, degC")->required()->check(CLI::Range(-40.0, 85.0));
    encode->add_flag("--charging", b.charging, "the charger is connected");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "user_can_message: %s\n", e.what());
        return 2;
    }
    if (dbc->parsed()) {
        std::fputs(swarmbot::socketcan::write_dbc(user::protocol).c_str(), stdout);
    } else {
        const swarmbot::socketcan::Frame f = user::encode(b);
        std::printf("%03X#", static_cast<unsigned>(f.id));
        for (std::size_t i = 0; i < f.len; ++i) std::printf("%02X", f.data[i]);
        std::printf("\n");
    }
    return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
}
