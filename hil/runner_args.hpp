// runner_args.hpp - the command line every lockstep runner (pil_hessi, pil_gro) shares.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

namespace hil {

struct RunnerArgs {
    std::string scenario_path;
    std::string bus = "inproc";
    std::string out_dir = ".";
    uint64_t seed = 1;
    double speed = 0.0;              ///< 0 = as fast as possible
    double duration_override = -1.0; ///< < 0: the scenario's duration_s
    double kill_at = -1.0;           ///< < 0: no kill
    int dead_ticks = -1;             ///< < 0: the scenario's
    int tick_timeout_ms = -1;        ///< < 0: the scenario's
    std::string fsw_path;            ///< --fsw: the flight node executable (SocketCAN); empty = the build's
    bool spawn = true;               ///< --no-spawn: the flight node process is started by someone else
};

/// The flight node executable a SocketCAN run starts: --fsw if given, else <build>/fsw/<name>, where <build>
/// is two directories above this runner (build/hil/pil_x -> build/fsw/<name>).
std::string flight_binary(const RunnerArgs& args, const char* name);

/// Runner-specific options: called with the option and a function that returns its value (exiting with a
/// message when it is missing); returns false when the option is unknown. May throw on a bad value.
using ExtraOption = std::function<bool(const std::string& opt, const std::function<std::string()>& value)>;

/// Parses argv into `out`. Returns -1 to go on, or the exit status (0 after --help, 2 on an error, with a
/// message on stderr naming `prog`). `usage(FILE*)` prints the help.
int parse_runner_args(int argc, char** argv, const char* prog, void (*usage)(std::FILE*), RunnerArgs& out,
                      const ExtraOption& extra);

}  // namespace hil
