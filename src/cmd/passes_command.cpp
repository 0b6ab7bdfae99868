// passforge passes: the pass registry as a listing or as docs/passes.md's table.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include "cmd/command.h"
#include "passes/pass_registry.h"

namespace pf {
namespace {

// EXR channel names as written: "<pass>.<channel>", beauty's bare (image_types.h).
std::string channelText(const PassDef& p) {
  if (p.source == PassDef::Source::Beauty)
    return fmt::format("`{}` (bare names)", fmt::join(p.channels, " "));
  if (p.source == PassDef::Source::Crypto)  // the rank layers, two ranks each
    return fmt::format("`{}NN.{}`", p.cryptoType, fmt::join(p.channels, "/"));
  return fmt::format("`{}.{}`", p.name, fmt::join(p.channels, "/"));
}

std::string passTableMarkdown() {
  std::string out =
      "| pass | class | channels | what it holds |\n"
      "|---|---|---|---|\n";
  for (const PassDef& p : builtinPasses())
    out += fmt::format("| `{}` | {} | {} | {} |\n", p.name, toString(p.passClass), channelText(p),
                       p.doc);
  return out;
}

std::string passListing() {
  std::string out;
  for (const PassDef& p : builtinPasses())
    out += fmt::format("{:<22} {:<11} {:<5} {}\n", p.name, toString(p.passClass),
                       fmt::format("{}", fmt::join(p.channels, "")), p.doc);
  return out;
}

}  // namespace

CommandAction setupPassesCommand(CLI::App& sub) {
  auto markdown = std::make_shared<bool>(false);
  sub.add_flag("--markdown", *markdown,
               "Print the pass table as Markdown (the generated table in docs/passes.md)");
  sub.footer(
      "Light groups add diffuse_<group> and specular_<group> (class light_group).\n"
      "Beauty is the sum of the lighting passes in this order.");
  return [markdown] {
    fmt::print("{}", *markdown ? passTableMarkdown() : passListing());
    return 0;
  };
}

}  // namespace pf
