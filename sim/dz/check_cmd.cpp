// `dz check SCENARIO.json` and `dz check --batch` (docs/cli.md, docs/scenario-format.md).
#include <cstdio>
#include <iostream>
#include <string>

#include "sim/dz/commands.hpp"
#include "sim/lib/check_run.hpp"
#include "sim/lib/scenario_io.hpp"

namespace dz::cli {

const char* check_usage() {
  return "usage: dz check SCENARIO.json      one scenario -> one JSON object on stdout\n"
         "       dz check -                  the same, scenario read from stdin\n"
         "       dz check --batch            JSON Lines on stdin -> one JSON line per input line\n"
         "  a bad scenario gives {\"error\": \"field '...': ...\"}: exit 2 for a single file, the\n"
         "  batch goes on. Exit 1 if the search returned a non-ok status (delta = 0).\n"
         "  Input: at most 1 MiB per file, stdin or batch line.\n"
         "  SCENARIO format: docs/scenario-format.md\n";
}

namespace {

std::string dump_line(const sim::Json& j) {
  return j.dump(-1, ' ', false, sim::Json::error_handler_t::replace);
}

// One batch line -> one output object; never throws for bad input.
sim::Json check_line(const std::string& line) {
  sim::Json id;
  try {
    if (line.find_first_not_of(" \t\r") == std::string::npos)
      throw sim::InputError("", "empty line");
    const sim::Json doc = sim::parse_json_text(line);
    if (doc.is_object() && doc.contains("id")) id = doc["id"];
    return sim::run_check(sim::parse_scenario(doc));
  } catch (const sim::InputError& e) {
    return sim::error_object(e.what(), id);
  } catch (const std::exception& e) {
    return sim::error_object(std::string("internal: ") + e.what(), id);
  }
}

int status_exit(const sim::Json& out) {
  return out.value("status", std::string()) == "ok" ? kExitOk : kExitFailure;
}

}  // namespace

int run_check(const std::vector<std::string>& argv) {
  const Args a = parse_args(argv, {}, {"help", "batch"});
  if (a.has("help")) {
    std::fputs(check_usage(), stdout);
    return kExitOk;
  }
  if (a.has("batch")) {
    if (!a.positional.empty()) throw UsageError("check --batch reads stdin and takes no file");
    std::string line;
    bool too_long = false;
    while (sim::read_bounded_line(std::cin, line, too_long)) {
      const sim::Json result = too_long ? sim::error_object(sim::over_input_limit("line is"), nullptr)
                                        : check_line(line);
      const std::string out = dump_line(result);
      std::fwrite(out.data(), 1, out.size(), stdout);
      std::fputc('\n', stdout);
      std::fflush(stdout);
    }
    return kExitOk;
  }
  if (a.positional.size() != 1)
    throw UsageError("check takes one SCENARIO.json (or - or --batch), got " +
                     std::to_string(a.positional.size()));
  const std::string& path = a.positional[0];
  sim::Json id;
  sim::Json out;
  try {
    std::string text;
    if (path == "-") {
      text = sim::read_bounded_stream(std::cin, "stdin is");
    } else {
      text = sim::read_text_file(path);
    }
    const sim::Json doc = sim::parse_json_text(text);
    if (doc.is_object() && doc.contains("id")) id = doc["id"];
    out = sim::run_check(sim::parse_scenario(doc));
  } catch (const sim::InputError& e) {
    // The error object on stdout keeps the output machine-readable; stderr gets the usual line.
    std::puts(dump_line(sim::error_object(e.what(), id)).c_str());
    std::fprintf(stderr, "dz: error: %s\n", e.what());
    return kExitUsage;
  }
  std::puts(dump_line(out).c_str());
  return status_exit(out);
}

}  // namespace dz::cli
