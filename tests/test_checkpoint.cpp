// Checkpoint reading: torch.save's zip format (fixtures made by tools/make_checkpoint_fixture.py
// with real torch.save), safetensors, malformed files, and strict loading by key.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "net/checkpoint/checkpoint_weights.h"
#include "net/checkpoint/error.h"
#include "net/checkpoint/pickle.h"
#include "net/checkpoint/safetensors.h"
#include "net/checkpoint/state_dict.h"
#include "net/checkpoint/zip_archive.h"
#include "net/detweights.h"
#include "tests/support.h"

using namespace bidacl;
using namespace bidacl::checkpoint;
using namespace std::string_literals;

namespace {

std::string fixture(const std::string& name) { return test::fixturePath("checkpoint/" + name); }

std::vector<uint8_t> fileBytes(const std::string& path) {
  const Bytes b = readFile(path);
  return std::vector<uint8_t>(b.data, b.data + b.size);
}

StateDict parse(const std::vector<uint8_t>& bytes, const std::string& name = "mem.pth") {
  return parseStateDict(Bytes::own(bytes), name);
}

const StoredTensor& get(const StateDict& sd, const std::string& key) {
  const StoredTensor* t = sd.find(key);
  REQUIRE_MESSAGE(t, "missing key " << key);
  return *t;
}

std::vector<float> floats(const StateDict& sd, const std::string& key) { return get(sd, key).toFloat(); }

template <typename T>
std::vector<T> as(const StoredTensor& t) {
  const std::vector<uint8_t> b = t.denseBytes();
  std::vector<T> r(b.size() / sizeof(T));
  std::memcpy(r.data(), b.data(), b.size());
  return r;
}

// The message of the CheckpointError that loading `bytes` throws ("" when none is thrown).
std::string errorOf(const std::vector<uint8_t>& bytes, const std::string& name = "mem.pth") {
  try {
    parse(bytes, name);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

// The values of nested.pth, whatever the layout of their storage.
void checkNestedValues(const StateDict& sd) {
  const std::vector<std::string> order = {"conv.weight", "conv.bias", "half", "bf16", "f64", "i32", "u8", "flags",
                                          "bn.running_mean", "bn.running_var", "bn.num_batches_tracked", "big",
                                          "transposed", "full", "every_other", "layer.norm3.weight",
                                          "layer.downsample.1.weight", "param", "empty"};
  REQUIRE(sd.size() == order.size());
  for (size_t i = 0; i < order.size(); ++i) CHECK(sd.tensors()[i].key == order[i]);

  const auto w = floats(sd, "conv.weight");
  CHECK(get(sd, "conv.weight").shape() == Shape{2, 3, 2, 2});
  REQUIRE(w.size() == 24);
  for (size_t i = 0; i < w.size(); ++i) CHECK(w[i] == static_cast<float>(i) * 0.25f - 1.f);
  CHECK(get(sd, "conv.bias").dtype() == DType::Float16);
  CHECK(floats(sd, "conv.bias") == std::vector<float>{0.5f, -1.25f});
  const auto h = floats(sd, "half");
  CHECK(h[0] == 0x1p-24f);  // the smallest subnormal half
  CHECK(h[1] == 65504.f);
  CHECK((std::isinf(h[2]) && h[2] < 0));
  CHECK(h[3] == 0.333251953125f);
  CHECK((h[4] == 0.f && std::signbit(h[4])));
  CHECK(get(sd, "bf16").dtype() == DType::BFloat16);
  CHECK(floats(sd, "bf16") == std::vector<float>{1.5f, -0x1p-7f, 0x1.c4p+127f});
  CHECK(floats(sd, "f64") == std::vector<float>{0.1f, -2.5f});
  CHECK(as<int32_t>(get(sd, "i32")) == std::vector<int32_t>{-5, 7});
  CHECK(as<uint8_t>(get(sd, "u8")) == std::vector<uint8_t>{0, 200, 255});
  CHECK(floats(sd, "flags") == std::vector<float>{1.f, 0.f, 1.f});
  CHECK(get(sd, "flags").dtype() == DType::Bool);
  CHECK(floats(sd, "bn.running_mean") == std::vector<float>{0.1f, 0.2f, 0.3f});
  const auto& counter = get(sd, "bn.num_batches_tracked");
  CHECK(counter.shape().empty());
  CHECK(as<int64_t>(counter) == std::vector<int64_t>{42});
  CHECK(as<int64_t>(get(sd, "big")) == std::vector<int64_t>{-(int64_t(1) << 40), (int64_t(1) << 40) + 3});

  CHECK(get(sd, "transposed").shape() == Shape{4, 3});
  CHECK(floats(sd, "transposed") == std::vector<float>{0, 4, 8, 1, 5, 9, 2, 6, 10, 3, 7, 11});
  CHECK(floats(sd, "every_other") == std::vector<float>{1.5f, 4.5f, 7.5f, 10.5f, 13.5f});
  CHECK(floats(sd, "layer.norm3.weight") == std::vector<float>{0.25f, -0.5f, 0.75f});
  CHECK(floats(sd, "layer.downsample.1.weight") == std::vector<float>{0.25f, -0.5f, 0.75f});
  CHECK(floats(sd, "param") == std::vector<float>{3.f, 4.f});
  CHECK(get(sd, "empty").shape() == Shape{0, 3});
  CHECK(get(sd, "empty").toFloat().empty());
}

// How torch.save laid out nested.pth's views.
void checkNestedViews(const StateDict& sd) {
  // A transposed (non-contiguous) tensor: its values above came out in C order of its shape.
  const auto& tr = get(sd, "transposed");
  CHECK(tr.strides() == Shape{1, 4});
  CHECK(!tr.contiguous());
  // Two views of one storage: a strided slice with an offset.
  const auto& full = get(sd, "full");
  const auto& odd = get(sd, "every_other");
  CHECK(&full.storage() == &odd.storage());
  CHECK(odd.offset() == 1);
  CHECK(odd.strides() == Shape{2});
  CHECK(!full.sameData(odd));
  // One tensor saved under two keys.
  CHECK(get(sd, "layer.norm3.weight").sameData(get(sd, "layer.downsample.1.weight")));
}

}  // namespace

TEST_CASE("torch.save checkpoint: {'model': …} layout, module. prefix, every dtype, views, shared storage") {
  const StateDict sd = loadStateDict(fixture("nested.pth"));
  CHECK(sd.format == "PyTorch zip (archive 'nested')");
  CHECK(sd.layout == "{'model': state dict}");
  CHECK(sd.otherEntries == std::vector<std::string>{"meta", "step"});
  CHECK(sd.strippedPrefix == "module.");
  checkNestedValues(sd);
  checkNestedViews(sd);

  const StateDictSummary s = summarize(sd);
  CHECK(s.tensors == 19);
  CHECK(s.sharedViews == 1);  // layer.downsample.1.weight is layer.norm3.weight
  CHECK(s.learnable == 78);   // 81 values less the 3 shared ones; every_other counts: another view
  CHECK(s.statistics == 6);
  CHECK(s.counters == 1);
  CHECK(s.dtypes.at("float32") == 10);
  CHECK(s.dtypes.at("int64") == 2);
  CHECK(s.dtypes.size() == 8);
}

TEST_CASE("pickle protocol 4, deflated entries and ZIP64 records give the same tensors") {
  for (const char* name : {"protocol4.pth", "deflated.pth", "zip64.pth"}) {
    CAPTURE(name);
    const StateDict sd = loadStateDict(fixture(name));
    CHECK(sd.layout == "{'model': state dict}");
    checkNestedValues(sd);
    checkNestedViews(sd);
  }
}

TEST_CASE("bare and {'state_dict': …} layouts of a real module; norm3 is also downsample.1") {
  const StateDict bare = loadStateDict(fixture("bare.pth"));
  const StateDict wrapped = loadStateDict(fixture("state_dict.pth"));
  CHECK(bare.layout == "bare state dict");
  CHECK(bare.strippedPrefix.empty());
  CHECK(wrapped.layout == "{'state_dict': state dict}");
  CHECK(wrapped.strippedPrefix == "module.");
  CHECK(wrapped.otherEntries == std::vector<std::string>{"epoch"});
  REQUIRE(bare.size() == 14);
  REQUIRE(wrapped.size() == 14);
  // The fixture holds the deterministic recipe's values, the shared norm those of its downsample.1 name.
  for (const auto& nt : bare.tensors()) {
    CAPTURE(nt.key);
    std::string recipeKey = nt.key;
    if (recipeKey.rfind("norm3.", 0) == 0) recipeKey.replace(0, 6, "downsample.1.");
    CHECK(nt.tensor.toFloat() == detweights::values(recipeKey, nt.tensor.shape()));
    CHECK(wrapped.tensors()[&nt - &bare.tensors()[0]].key == nt.key);
    CHECK(get(wrapped, nt.key).toFloat() == nt.tensor.toFloat());
    if (recipeKey != nt.key) CHECK(nt.tensor.sameData(get(bare, recipeKey)));
  }
  const StateDictSummary s = summarize(bare);
  CHECK(s.sharedViews == 5);
  CHECK(s.learnable == 4 * 2 * 9 + 4 + 4 + 4 + 4 * 2 + 4);
  CHECK(s.statistics == 8);
  CHECK(s.counters == 1);
}

TEST_CASE("safetensors: the hand-written fixture, and a round trip of every dtype and view") {
  const StateDict tiny = loadStateDict(fixture("tiny.safetensors"));
  CHECK(tiny.format == "safetensors");
  CHECK(tiny.metadata.at("made_by") == "make_checkpoint_fixture.py");
  CHECK(floats(tiny, "a") == std::vector<float>{1.f, -2.f, 3.5f, 0.25f});
  CHECK(get(tiny, "a").shape() == Shape{2, 2});
  CHECK(floats(tiny, "b") == std::vector<float>{0.5f, -1.f, 2.f});
  CHECK(as<int64_t>(get(tiny, "c")) == std::vector<int64_t>{-9});

  StateDict nested = loadStateDict(fixture("nested.pth"));
  nested.metadata["note"] = "quote \" and \\ and \n";
  const std::string out = (std::filesystem::temp_directory_path() / "bidacl_test_roundtrip.safetensors").string();
  writeSafetensors(nested, out);
  const std::vector<uint8_t> written = fileBytes(out);
  std::filesystem::remove(out);
  uint64_t headerSize = 0;
  std::memcpy(&headerSize, written.data(), 8);
  CHECK((8 + headerSize) % 8 == 0);  // data aligned
  const StateDict back = parse(written, "roundtrip.safetensors");
  CHECK(back.metadata.at("note") == nested.metadata.at("note"));
  checkNestedValues(back);  // views written densely
  for (const auto& nt : nested.tensors()) {
    CHECK(get(back, nt.key).dtype() == nt.tensor.dtype());
    CHECK(get(back, nt.key).denseBytes() == nt.tensor.denseBytes());
  }
}

TEST_CASE("malformed checkpoints fail with a clear message naming the file") {
  const struct {
    const char* file;
    const char* message;
  } cases[] = {
      {"forbidden_global.pth", "forbidden global 'posix.system'"},
      {"unknown_dtype.pth", "unknown dtype: storage class torch.ComplexFloatStorage"},
      {"short_storage.pth", "storage '0' declares 72 float32 elements (72 × 4 bytes) but bare/data/0 holds only 284 bytes"},
      {"bad_opcode.pth", "unsupported opcode 0xff"},
      {"truncated_pickle.pth", "pickle: truncated"},
      {"huge_shape.pth", "needs 1099511627776 elements, its storage holds 3"},
      {"huge_storage.pth", "declares 1099511627776 float32 elements"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.file);
    const std::string path = fixture(c.file);
    CHECK_THROWS_WITH_AS(loadStateDict(path), doctest::Contains(c.message), CheckpointError);
    CHECK_THROWS_WITH_AS(loadStateDict(path), doctest::Contains(path.c_str()), CheckpointError);
  }
  CHECK_THROWS_WITH_AS(loadStateDict(fixture("no_such_file.pth")), doctest::Contains("no_such_file.pth: cannot open"),
                       CheckpointError);
  CHECK_THROWS_WITH_AS(loadStateDict(test::fixturePath("checkpoint")), doctest::Contains("checkpoint: cannot open: not a regular file"),
                       CheckpointError);
  CHECK(errorOf({}) == "mem.pth: neither a PyTorch zip checkpoint nor a safetensors file");
  CHECK(errorOf({'h', 'e', 'l', 'l', 'o'}) == "mem.pth: neither a PyTorch zip checkpoint nor a safetensors file");
  CHECK(errorOf({0x80, 0x02, 0x8a, 0x0a}).find("legacy torch.save format") != std::string::npos);
}

TEST_CASE("zip damage: truncation, CRC mismatch, sizes past the end, central directory lies") {
  const std::vector<uint8_t> good = fileBytes(fixture("nested.pth"));
  const std::string dataName = "nested/data/0";

  // Every truncation fails cleanly (most lose the end record; the last bytes cut the comment-free EOCD).
  for (size_t n = 0; n < good.size(); n += (n < 64 || good.size() - n < 64) ? 1 : 37) {
    CAPTURE(n);
    CHECK(!errorOf(std::vector<uint8_t>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n))).empty());
  }
  std::vector<uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(good.size() / 2));
  CHECK(errorOf(cut).find("no end-of-central-directory record") != std::string::npos);

  // A flipped byte inside a stored tensor: the CRC catches it.
  ZipArchive zip(Bytes::own(good), "nested.pth");
  const auto* e = zip.find("nested/data/0");
  REQUIRE(e);
  const size_t header = static_cast<size_t>(e->localHeaderOffset);
  const size_t storageStart = header + 30 + (good[header + 26] | good[header + 27] << 8) + (good[header + 28] | good[header + 29] << 8);
  CHECK(storageStart % 64 == 0);  // torch aligns storages
  std::vector<uint8_t> flipped = good;
  flipped[storageStart + 5] ^= 0x40;
  CHECK(errorOf(flipped) == "mem.pth: CRC mismatch in entry 'nested/data/0' (corrupt file)");

  // The central directory's sizes of data/0 claim 0xfffffff0 bytes.
  const auto central = std::search(good.begin() + static_cast<std::ptrdiff_t>(storageStart), good.end(), dataName.begin(),
                                   dataName.end());
  REQUIRE(central != good.end());
  std::vector<uint8_t> lying = good;
  const size_t entry = static_cast<size_t>(central - good.begin()) - 46;
  for (size_t k : {entry + 20, entry + 24}) lying[k] = 0xf0, lying[k + 1] = lying[k + 2] = lying[k + 3] = 0xff;
  CHECK(errorOf(lying).find("truncated: entry 'nested/data/0' needs 4294967280 bytes") != std::string::npos);
  // … and an entry count far beyond what the directory can hold.
  std::vector<uint8_t> many = good;
  const size_t eocd = good.size() - 22;
  REQUIRE(good[eocd] == 0x50);
  many[eocd + 10] = many[eocd + 11] = 0xfe;
  CHECK(errorOf(many).find("central directory declares 65278 entries") != std::string::npos);
}

TEST_CASE("no single flipped byte makes the reader crash or throw anything but CheckpointError") {
  const std::vector<uint8_t> good = fileBytes(fixture("protocol4.pth"));
  size_t failed = 0;
  for (size_t i = 0; i < good.size(); ++i) {
    std::vector<uint8_t> bad = good;
    bad[i] ^= 0xff;
    try {
      parse(bad);
    } catch (const CheckpointError&) {
      ++failed;
    }
  }
  // The CRCs guard the entries; only bytes the format does not check (timestamps, padding) are harmless.
  CHECK(failed > good.size() / 2);
}

TEST_CASE("pickle subset: globals are refused by name, the stack and memo are checked") {
  const StorageLoader noStorage = [](const std::string&, DType, int64_t) -> std::shared_ptr<const Storage> { return nullptr; };
  auto error = [&](const std::string& pickle) {
    try {
      unpickle(Bytes::own(std::vector<uint8_t>(pickle.begin(), pickle.end())), "p.pkl", noStorage);
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Protocol 4 STACK_GLOBAL of builtins.eval; GLOBAL of os.system; then opcodes outside the subset.
  CHECK(error("\x80\x04\x8c\x08" "builtins\x8c\x04" "eval\x93.").find("forbidden global 'builtins.eval'") != std::string::npos);
  CHECK(error("\x80\x02" "cos\nsystem\n.").find("forbidden global 'os.system'") != std::string::npos);
  CHECK(error("\x80\x02" "ccollections\nOrderedDict\n)R" "ccollections\nOrderedDict\nR.")
            .find("REDUCE needs a callable global, found dict (0 items)") != std::string::npos);
  CHECK(error("\x80\x02" "ccollections\nOrderedDict\nNR.").find("REDUCE needs an argument tuple, found None") !=
        std::string::npos);
  CHECK(error("\x80\x02" "ctorch\nFloatStorage\n)R.").find("torch.FloatStorage cannot be called") != std::string::npos);
  CHECK(error("\x80\x02i__main__\nX\n.").find("unsupported opcode 0x69") != std::string::npos);  // INST
  CHECK(error("\x80\x06.").find("pickle protocol 6") != std::string::npos);
  CHECK(error("\x80\x02h\x05.").find("memo entry 5 is undefined") != std::string::npos);
  CHECK(error("\x80\x02" "a.").find("stack underflow") != std::string::npos);
  CHECK(error("\x80\x02" "\x8a\x09" "123456789.").find("integer wider than 64 bits") != std::string::npos);
  CHECK(error("\x80\x02X\xff\xff\xff\x7f" "abc.").find("truncated: needs 2147483647 more bytes") != std::string::npos);
  CHECK(error("\x80\x02]]N.").find("STOP with 3 objects") != std::string::npos);

  // What torch.save's objects do need, including a cycle (a list that contains itself).
  const std::string ok = "\x80\x02}q\x00(X\x01\x00\x00\x00" "a]q\x01h\x01" "aX\x01\x00\x00\x00" "b\x8a\x02\xff\x7f" "u."s;
  const PickleGraph g = unpickle(Bytes::own(std::vector<uint8_t>(ok.begin(), ok.end())), "p.pkl", noStorage);
  REQUIRE(g.root->kind == PyObject::Kind::Dict);
  REQUIRE(g.root->items.size() == 4);
  CHECK(g.root->items[1]->items[0] == g.root->items[1]);
  CHECK(g.root->items[3]->i == 0x7fff);
}

TEST_CASE("float16 widening is exact for all 65536 values") {
  for (uint32_t h = 0; h < 65536; ++h) {
    _Float16 native;
    const uint16_t bits = static_cast<uint16_t>(h);
    std::memcpy(&native, &bits, 2);
    const float expected = static_cast<float>(native), got = halfToFloat(bits);
    if (std::isnan(expected)) {
      CHECK(std::isnan(got));
    } else {
      uint32_t a, b;
      std::memcpy(&a, &expected, 4);
      std::memcpy(&b, &got, 4);
      if (a != b) CHECK_MESSAGE(a == b, "half 0x" << std::hex << h);
    }
  }
}

TEST_CASE("safetensors headers that lie are refused") {
  auto file = [](const std::string& header, size_t dataBytes) {
    std::vector<uint8_t> b(8 + header.size() + dataBytes, 0);
    const uint64_t n = header.size();
    std::memcpy(b.data(), &n, 8);
    std::copy(header.begin(), header.end(), b.begin() + 8);
    return b;
  };
  CHECK(errorOf(file(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", 8), "w.safetensors").empty());
  CHECK(errorOf(file(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", 4), "w.safetensors")
            .find("truncated: data ends at 8, the file holds 4 data bytes") != std::string::npos);
  CHECK(errorOf(file(R"({"w":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", 8), "w.safetensors")
            .find("do not hold 3 float32") != std::string::npos);
  CHECK(errorOf(file(R"({"w":{"dtype":"C64","shape":[1],"data_offsets":[0,8]}})", 8), "w.safetensors")
            .find("unknown dtype 'C64'") != std::string::npos);
  CHECK(errorOf(file(R"({"w":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,8]}})", 8), "w.safetensors")
            .find("shape overflows") != std::string::npos);
  const std::string syntax = errorOf(file(R"({"w":{"dtype":"F32" "shape":[2]}})", 8), "w.safetensors");
  CHECK(syntax.find("w.safetensors: safetensors header: JSON: parse error at line 1, column 27") == 0);
  CHECK(syntax.find("expected '}'") != std::string::npos);
  CHECK(errorOf(file("{\"w\":" + std::string(40, '[') + std::string(40, ']') + "}", 0), "w.safetensors")
            .find("JSON: nesting deeper than 32") != std::string::npos);
}

TEST_CASE("safetensors headers: a key given twice, integers out of range or written as reals, bad UTF-8") {
  auto header = [](const std::string& json) {
    std::vector<uint8_t> b(8 + json.size() + 8, 0);
    const uint64_t n = json.size();
    std::memcpy(b.data(), &n, 8);
    std::copy(json.begin(), json.end(), b.begin() + 8);
    return errorOf(b, "w.safetensors");
  };
  auto entry = [](const std::string& shape, const std::string& offsets) {
    return R"({"dtype":"F32","shape":)" + shape + R"(,"data_offsets":)" + offsets + "}";
  };
  const std::string w = entry("[2]", "[0,8]");
  CHECK(header("{\"w\":" + w + "}").empty());
  CHECK(header("{\"w\":" + w + ",\"v\":" + w + "}").empty());  // two tensors may share bytes
  CHECK(header("{\"w\":" + w + ",\"w\":" + w + "}") ==
        "w.safetensors: safetensors header: JSON: member \"w\" given twice in one object");
  CHECK(header(R"({"w":{"dtype":"F32","dtype":"F16","shape":[2],"data_offsets":[0,8]}})").find("member \"dtype\" given twice") !=
        std::string::npos);
  // Only within one object: the same names in sibling and nested objects are fine.
  CHECK(header(R"({"__metadata__":{"w":"x"},"w":)" + w + "}").empty());
  for (const char* shape : {"[2.0]", "[-2]", "[2e0]", "[18446744073709551616]", "[9223372036854775808,0]", "[\"2\"]"})
    CHECK_MESSAGE(header("{\"w\":" + entry(shape, "[0,8]") + "}") == "w.safetensors: safetensors entry 'w': bad shape", shape);
  for (const char* offsets : {"[0,8.0]", "[-0.0,8]", "[0,18446744073709551624]", "[null,8]"})
    CHECK_MESSAGE(header("{\"w\":" + entry("[2]", offsets) + "}") == "w.safetensors: safetensors entry 'w': bad data_offsets",
                  offsets);
  CHECK(header("{\"w\xff\":" + w + "}").find("JSON: parse error") != std::string::npos);
}

namespace {

// The Block of make_checkpoint_fixture.py, declared as a network's layers will declare
// theirs: norm3 is one module that the state dict lists twice.
void declareBlock(const ParamScope& s) {
  s.sub("conv1").get("weight", {4, 2, 3, 3});
  s.sub("conv1").get("bias", {4});
  const ParamScope norm = s.aliased({"norm3", "downsample.1"});
  for (const char* name : {"weight", "bias", "running_mean", "running_var"}) norm.get(name, {4});
  norm.expectUnused("num_batches_tracked");
  s.sub("downsample.0").get("weight", {4, 2, 1, 1});
  s.sub("downsample.0").get("bias", {4});
}

// Runs declareBlock against a source, returning what it was served, by first key.
std::map<std::string, std::vector<float>> served(WeightSource& source) {
  struct Capture : WeightSource {
    WeightSource& inner;
    std::map<std::string, std::vector<float>> got;
    explicit Capture(WeightSource& s) : inner(s) {}
    ref::HostTensor fetch(const ParamSpec& spec) override {
      ref::HostTensor t = inner.fetch(spec);
      if (spec.read) {
        CHECK(t.shape == spec.shape);
        got[spec.keys.front()] = t.data;
      }
      return t;
    }
  } capture(source);
  declareBlock(ParamScope(capture));
  return capture.got;
}

}  // namespace

TEST_CASE("strict loading by key: exact fit, and every problem reported together by name") {
  const StateDict bare = loadStateDict(fixture("bare.pth"));
  CheckpointWeights fromFile(bare, true, "block");
  detweights::DeterministicWeights recipe;
  const auto loaded = served(fromFile);
  const LoadReport report = fromFile.finish();
  CHECK(report.ok());
  CHECK(report.declared == 14);
  CHECK(report.matched == 14);
  CHECK(loaded == served(recipe));  // downsample.1's values for the shared norm, in both
  CHECK(loaded.at("norm3.weight") == detweights::values("downsample.1.weight", {4}));

  // Different values under the two names: the last name wins, as in PyTorch.
  StateDict distinct = bare;
  distinct.add("norm3.bias", StoredTensor::fromFloats({4}, {9, 9, 9, 9}));
  CheckpointWeights fromDistinct(distinct, true);
  CHECK(served(fromDistinct).at("norm3.bias") == get(bare, "downsample.1.bias").toFloat());
  distinct.add("downsample.1.bias", StoredTensor::fromFloats({4}, {7, 7, 7, 7}));
  CHECK(served(fromDistinct).at("norm3.bias") == std::vector<float>{7, 7, 7, 7});

  // A half-precision checkpoint is served as float32.
  StateDict half;
  half.file = "half.pth";
  for (const auto& nt : bare.tensors()) {
    if (nt.tensor.dtype() != DType::Float32) {
      half.add(nt.key, nt.tensor);
      continue;
    }
    std::vector<uint8_t> bytes(static_cast<size_t>(nt.tensor.numel()) * 2);
    const std::vector<uint16_t> h = {0x3c00};  // 1.0
    for (size_t i = 0; i < bytes.size(); i += 2) std::memcpy(&bytes[i], h.data(), 2);
    half.add(nt.key, StoredTensor::dense(DType::Float16, nt.tensor.shape(), bytes));
  }
  CheckpointWeights fromHalf(half, true);
  CHECK(served(fromHalf).at("conv1.weight") == std::vector<float>(72, 1.f));
  CHECK(fromHalf.finish().ok());

  // Missing, unexpected and mis-shaped keys, all named with their shapes.
  StateDict bad;
  bad.file = "bad.pth";
  for (const auto& nt : bare.tensors())
    if (nt.key != "downsample.0.bias" && nt.key != "norm3.running_var") bad.add(nt.key, nt.tensor);
  bad.add("conv1.weight", StoredTensor::fromFloats({4, 3, 3, 3}, std::vector<float>(108, 0.5f)));
  bad.add("extra.weight", StoredTensor::fromFloats({2}, {1, 2}));
  CheckpointWeights strict(bad, true, "block");
  const auto servedStrict = served(strict);
  CHECK(servedStrict.at("conv1.weight") == std::vector<float>(72, 0.f));  // a wrong shape is never served
  try {
    strict.finish();
    FAIL("strict loading accepted a checkpoint that does not fit");
  } catch (const CheckpointError& e) {
    const std::string m = e.what();
    CHECK(m.find("bad.pth: does not fit block (--non-strict loads it anyway): 11 of 14 keys match; 2 missing, "
                 "1 unexpected, 1 with another shape") == 0);
    CHECK(m.find("missing     downsample.0.bias (4)") != std::string::npos);
    CHECK(m.find("missing     norm3.running_var (4)") != std::string::npos);
    CHECK(m.find("unexpected  extra.weight (2)") != std::string::npos);
    CHECK(m.find("shape       conv1.weight: expected 4x2x3x3, found 4x3x3x3") != std::string::npos);
  }
  CheckpointWeights lenient(bad, false, "block");
  const auto servedLenient = served(lenient);
  const LoadReport r = lenient.finish();
  CHECK(!r.ok());
  CHECK(r.missing.size() == 2);
  CHECK(r.unexpected.size() == 1);
  CHECK(r.mismatched.size() == 1);
  CHECK(servedLenient.at("downsample.0.bias") == std::vector<float>(4, 0.f));
  // norm3.running_var is missing but its other name is present: served from there.
  CHECK(servedLenient.at("norm3.running_var") == get(bare, "downsample.1.running_var").toFloat());
}
