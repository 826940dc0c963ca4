#include "net/checkpoint/safetensors.h"

#include <fstream>
#include <stdexcept>
#include <utility>

#include "net/checkpoint/error.h"
#include "net/checkpoint/json.h"

namespace bidacl::checkpoint {
namespace {

uint64_t headerLength(const Bytes& b) {
  uint64_t n = 0;
  for (int i = 8; i-- > 0;) n = n << 8 | b.data[i];
  return n;
}

}  // namespace

bool looksLikeSafetensors(const Bytes& b) {
  if (b.size < 9) return false;
  const uint64_t n = headerLength(b);
  return n >= 2 && n <= b.size - 8 && b.data[8] == '{';
}

StateDict readSafetensors(const Bytes& b, const std::string& file) {
  if (!looksLikeSafetensors(b)) throw CheckpointError(file, "not a safetensors file (bad header length), or truncated");
  const uint64_t headerSize = headerLength(b);
  Json header;
  try {
    header = parseJson(reinterpret_cast<const char*>(b.data + 8), static_cast<size_t>(headerSize));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(file, std::string("safetensors header: ") + e.what());
  }
  if (!header.is_object()) throw CheckpointError(file, "safetensors header is not a JSON object");
  const uint64_t dataStart = 8 + headerSize, dataSize = b.size - dataStart;
  StateDict sd;
  sd.file = file;
  sd.format = "safetensors";
  sd.layout = "bare state dict";
  for (const auto& [key, info] : std::as_const(header).items()) {
    const std::string where = "safetensors entry '" + key + "': ";
    if (key == "__metadata__") {
      if (!info.is_object()) throw CheckpointError(file, where + "not an object");
      for (const auto& [k, v] : info.items()) {
        if (!v.is_string()) throw CheckpointError(file, where + "values must be strings");
        sd.metadata[k] = v.get<std::string>();
      }
      continue;
    }
    if (!info.is_object() || !info.contains("dtype") || !info.contains("shape") || !info.contains("data_offsets") ||
        !info["dtype"].is_string() || !info["shape"].is_array() || !info["data_offsets"].is_array() ||
        info["data_offsets"].size() != 2)
      throw CheckpointError(file, where + "needs dtype, shape and data_offsets [begin, end]");
    auto storage = std::make_shared<Storage>();
    storage->key = key;
    const std::string dtype = info["dtype"].get<std::string>();
    if (!dtypeFromSafetensors(dtype, storage->dtype)) throw CheckpointError(file, where + "unknown dtype '" + dtype + "'");
    Shape dims;
    uint64_t count = 1;
    for (const auto& d : info["shape"]) {
      const auto n = jsonInteger(d, 0);
      if (!n) throw CheckpointError(file, where + "bad shape");
      if (mulOverflows(count, static_cast<uint64_t>(*n), count)) throw CheckpointError(file, where + "shape overflows");
      dims.push_back(*n);
    }
    const auto first = jsonInteger(info["data_offsets"][0], 0), last = jsonInteger(info["data_offsets"][1], 0);
    if (!first || !last) throw CheckpointError(file, where + "bad data_offsets");
    const auto begin = static_cast<uint64_t>(*first), end = static_cast<uint64_t>(*last);
    uint64_t need;
    if (mulOverflows(count, elementSize(storage->dtype), need) || end < begin || end - begin != need)
      throw CheckpointError(file, where + "data_offsets [" + std::to_string(begin) + ", " + std::to_string(end) +
                                      ") do not hold " + shapeText(dims) + " " + dtypeName(storage->dtype));
    if (end > dataSize)
      throw CheckpointError(file, where + "truncated: data ends at " + std::to_string(end) + ", the file holds " +
                                      std::to_string(dataSize) + " data bytes");
    storage->numel = static_cast<int64_t>(count);
    storage->bytes = b.slice(static_cast<size_t>(dataStart + begin), static_cast<size_t>(need));
    Shape strides = contiguousStrides(dims);
    sd.add(key, StoredTensor(storage, 0, std::move(dims), std::move(strides)));
  }
  return sd;
}

void writeSafetensors(const StateDict& sd, const std::string& path) {
  Json entries = Json::object();
  if (!sd.metadata.empty()) entries["__metadata__"] = sd.metadata;
  uint64_t offset = 0;
  for (const auto& nt : sd.tensors()) {
    const uint64_t bytes = static_cast<uint64_t>(nt.tensor.numel()) * elementSize(nt.tensor.dtype());
    entries[nt.key] = {{"dtype", safetensorsCode(nt.tensor.dtype())},
                       {"shape", nt.tensor.shape()},
                       {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  std::string header;
  try {
    header = entries.dump();
  } catch (const Json::type_error&) {
    throw std::runtime_error(path + ": a tensor name or metadata string is not UTF-8 text");
  }
  header.append((8 - header.size() % 8) % 8, ' ');  // keeps the data 8-byte aligned
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  uint8_t length[8];
  for (int i = 0; i < 8; ++i) length[i] = static_cast<uint8_t>(static_cast<uint64_t>(header.size()) >> (8 * i));
  out.write(reinterpret_cast<const char*>(length), 8);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  for (const auto& nt : sd.tensors()) {
    const std::vector<uint8_t> data = nt.tensor.denseBytes();
    out.write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));
  }
  out.close();
  if (!out) throw std::runtime_error(path + ": write error");
}

}  // namespace bidacl::checkpoint
