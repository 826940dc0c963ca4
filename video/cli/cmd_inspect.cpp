#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "net/checkpoint/safetensors.h"
#include "net/checkpoint/state_dict.h"
#include "net/model_registry.h"
#include "video/cli/args.h"
#include "video/cli/commands.h"
#include "video/io/output_guard.h"

namespace bidacl::cli {
namespace {

using namespace checkpoint;

const std::vector<Option> kOptions = {
    {"list", false, "", "list every tensor: key, dtype, shape"},
    {"network", true, "", "compare with this network instead of the best-matching one", nonEmpty()},
    {"convert", true, "", "write the (normalised) state dict to this safetensors file", nonEmpty()},
    {"device", true, "", "OpenCL device the networks are declared on (default: BIDACL_DEVICE, first GPU, first device)", nonEmpty()},
};

// A match below this fraction of keys is not a claim about which network the file is.
constexpr double kPlausible = 0.5;

std::string grouped(int64_t v) {
  std::string s = std::to_string(v);
  for (int i = static_cast<int>(s.size()) - 3; i > (s[0] == '-' ? 1 : 0); i -= 3) s.insert(static_cast<size_t>(i), ",");
  return s;
}

// FILE may stand anywhere among the options.
std::string splitFile(const std::vector<std::string>& argv, std::vector<std::string>& options) {
  std::string file;
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) == 0) {
      options.push_back(a);
      const std::string name = a.substr(2, a.find('=') == std::string::npos ? std::string::npos : a.find('=') - 2);
      for (const auto& o : kOptions)
        if (o.name == name && o.takesValue && a.find('=') == std::string::npos && i + 1 < argv.size())
          options.push_back(argv[++i]);
    } else if (file.empty()) {
      file = a;
    } else {
      throw std::invalid_argument("inspect: one FILE only (got '" + file + "' and '" + a + "')");
    }
  }
  if (file.empty()) throw std::invalid_argument("inspect: which file? (bidacl inspect FILE.pth)");
  return file;
}

const net::NetworkDescription* wantedNetwork(const std::string& name) {
  if (name.empty()) return nullptr;
  const auto& registry = net::ModelRegistry::builtin();
  if (const auto* n = registry.find(name)) return n;
  std::string known;
  for (const auto& r : registry.networks()) known += (known.empty() ? "" : ", ") + r.name;
  throw std::invalid_argument("inspect: unknown network '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
}

void printNetwork(const StateDict& sd, const net::NetworkDescription* wanted, const std::string& device) {
  const auto& registry = net::ModelRegistry::builtin();
  if (registry.networks().empty()) {
    std::printf("network     none registered in this build yet, so the file is not matched to one\n");
    return;
  }
  ocl::Runtime rt(device, 1);
  net::NetworkMatch m;
  if (wanted) {
    m = {wanted, compareKeys(net::declaredParams(*wanted, rt).specs, sd, wanted->name)};
  } else {
    m = registry.match(sd, rt).front();
    if (m.score() < kPlausible) {
      std::printf("network     none of the %zu registered networks fits; closest: %s, where %s", registry.networks().size(),
                  m.network->name.c_str(), m.report.describe().c_str());
      return;
    }
  }
  const auto params = net::declaredParams(*m.network, rt);
  std::printf("network     %s (%s learnable parameters): %s", m.network->name.c_str(), grouped(params.learnable()).c_str(),
              m.report.describe().c_str());
}

int run(const std::vector<std::string>& argv) {
  std::vector<std::string> optionArgs;
  const std::string file = splitFile(argv, optionArgs);
  Args args("inspect", kOptions, optionArgs);
  if (args.has("convert")) io::checkOutputFile("--convert", args.get("convert"), {file});
  const net::NetworkDescription* wanted = wantedNetwork(args.get("network"));
  const StateDict sd = loadStateDict(file);
  const StateDictSummary s = summarize(sd);

  std::printf("file        %s\n", file.c_str());
  std::printf("format      %s\n", sd.format.c_str());
  std::string layout = sd.layout;
  for (size_t i = 0; i < sd.otherEntries.size(); ++i) layout += (i ? ", " : "; beside it: ") + sd.otherEntries[i];
  std::printf("layout      %s\n", layout.c_str());
  if (!sd.strippedPrefix.empty()) std::printf("prefix      '%s' removed from every key\n", sd.strippedPrefix.c_str());
  std::printf("tensors     %zu", s.tensors);
  if (s.sharedViews) std::printf(" (%zu share the data of another key)", s.sharedViews);
  std::string dtypes;
  for (const auto& [name, count] : s.dtypes) dtypes += (dtypes.empty() ? "" : ", ") + name + " " + std::to_string(count);
  std::printf("\ndtypes      %s\n", dtypes.empty() ? "-" : dtypes.c_str());
  std::printf("parameters  %s learnable (each shared tensor once), %s running-statistic values, %zu batch counters\n",
              grouped(s.learnable).c_str(), grouped(s.statistics).c_str(), s.counters);
  printNetwork(sd, wanted, args.get("device"));

  if (args.flag("list"))
    for (const auto& nt : sd.tensors())
      std::printf("  %-60s %-8s %s\n", nt.key.c_str(), dtypeName(nt.tensor.dtype()).c_str(), shapeText(nt.tensor.shape()).c_str());
  if (args.has("convert")) {
    StateDict out = sd;
    out.metadata["format"] = "pt";
    writeSafetensors(out, args.get("convert"));
    std::printf("wrote       %s (%zu tensors, safetensors)\n", args.get("convert").c_str(), out.size());
  }
  return 0;
}

}  // namespace

Command inspectCommand() {
  return {"inspect", "describe a checkpoint (.pth or .safetensors) and the network it fits",
          helpText("inspect FILE",
                   "Reads a PyTorch checkpoint (torch.save's zip format) or a safetensors file without\n"
                   "running any of its code, and prints its layout, tensor count, dtypes and learnable\n"
                   "parameter count (shared tensors once; running statistics and batch counters apart).\n"
                   "When networks are registered, says which one the file fits and lists every missing,\n"
                   "unexpected or mis-shaped key. --convert writes the state dict as safetensors.",
                   kOptions),
          run};
}

}  // namespace bidacl::cli
