#include "encoded_data.h"

#include <array>
#include <algorithm>
#include <climits>
#include <memory>
#include <stdexcept>

#include <zlib.h>

#include "../input_error.h"

namespace tc {

namespace {

constexpr std::array<std::int8_t, 256> makeBase64Table() {
  std::array<std::int8_t, 256> t{};
  for (auto& v : t) v = -1;
  const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(alphabet[i])] = static_cast<std::int8_t>(i);
  return t;
}
constexpr auto kBase64 = makeBase64Table();

bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

}  // namespace

std::uint64_t base64DecodedBound(std::uint64_t chars) { return (chars + 3) / 4 * 3; }

std::vector<std::uint8_t> decodeBase64(std::string_view text, const std::string& context) {
  std::vector<std::uint8_t> out;
  out.reserve(base64DecodedBound(text.size()));
  std::uint32_t acc = 0;
  int bits = 0;
  bool padding = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (isSpace(c)) continue;
    if (c == '=') {
      // VTK concatenates separately padded blocks ("header==data"), so padding ends a quantum,
      // not the text: reset and keep going.
      padding = true;
      acc = 0;
      bits = 0;
      continue;
    }
    const int v = kBase64[static_cast<unsigned char>(c)];
    if (v < 0)
      throw InputError(context + ": bad base64 character '" + std::string(1, c) + "' at offset " + std::to_string(i));
    padding = false;
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xFF));
    }
  }
  (void)padding;
  return out;
}

void inflateStreamInto(const std::function<std::size_t(const std::uint8_t*&)>& nextChunk, std::uint8_t* out,
                       std::uint64_t outBytes, const std::string& context) {
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) throw InputError(context + ": zlib init failed");
  std::uint64_t outDone = 0, inDone = 0;
  bool inputEnded = false;
  int rc = Z_OK;
  const auto fail = [&](const std::string& what) {
    inflateEnd(&zs);
    throw InputError(context + ": " + what);
  };
  while (rc != Z_STREAM_END) {
    if (zs.avail_in == 0 && !inputEnded) {
      const std::uint8_t* chunk = nullptr;
      const std::size_t got = nextChunk(chunk);
      inputEnded = got == 0;
      zs.next_in = const_cast<Bytef*>(chunk);
      zs.avail_in = static_cast<uInt>(got);
      inDone += got;
    }
    const std::uint64_t room = outBytes - outDone;
    std::uint8_t overflow;
    // With the output full, one spare byte detects data beyond the claimed size.
    zs.next_out = room == 0 ? &overflow : out + outDone;
    zs.avail_out = room == 0 ? 1u : static_cast<uInt>(std::min<std::uint64_t>(room, 1u << 30));
    const uInt before = zs.avail_out;
    rc = inflate(&zs, Z_NO_FLUSH);
    const uInt produced = before - zs.avail_out;
    if (room == 0 && produced > 0)
      fail("zlib data decode to more than the " + std::to_string(outBytes) + " bytes claimed");
    outDone += produced;
    if (rc == Z_STREAM_END) break;
    if (rc == Z_BUF_ERROR && zs.avail_in == 0 && inputEnded)
      fail("truncated zlib data (" + std::to_string(outDone) + " of " + std::to_string(outBytes) + " bytes decoded)");
    if (rc != Z_OK && rc != Z_BUF_ERROR)
      fail("bad zlib data near compressed byte " + std::to_string(inDone - zs.avail_in) + ": " +
           (zs.msg ? zs.msg : "error " + std::to_string(rc)));
  }
  inflateEnd(&zs);
  if (outDone != outBytes)
    throw InputError(context + ": zlib data decode to " + std::to_string(outDone) + " bytes, expected " +
                     std::to_string(outBytes));
}

void inflateInto(const std::uint8_t* data, std::size_t size, std::uint8_t* out, std::uint64_t outBytes,
                 const std::string& context) {
  std::size_t offset = 0;
  inflateStreamInto(
      [&](const std::uint8_t*& chunk) {
        chunk = data + offset;
        const std::size_t n = std::min<std::size_t>(size - offset, 1u << 30);
        offset += n;
        return n;
      },
      out, outBytes, context);
}

std::vector<std::uint8_t> inflateExactly(const std::uint8_t* data, std::size_t size, std::uint64_t expectedBytes,
                                         const std::string& context) {
  std::vector<std::uint8_t> out(expectedBytes);
  inflateInto(data, size, out.data(), expectedBytes, context);
  return out;
}

struct Deflater::Stream {
  z_stream z{};
};

Deflater::Deflater() : z_(std::make_unique<Stream>()) {
  if (deflateInit(&z_->z, Z_BEST_SPEED) != Z_OK) throw std::runtime_error("zlib compression failed");
}

Deflater::~Deflater() { deflateEnd(&z_->z); }

void Deflater::run(const std::uint8_t* data, std::size_t size, int flush) {
  z_->z.next_in = const_cast<Bytef*>(data);
  z_->z.avail_in = static_cast<uInt>(size);
  int rc;
  do {
    std::array<char, 1 << 16> chunk;
    z_->z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z_->z.avail_out = static_cast<uInt>(chunk.size());
    rc = ::deflate(&z_->z, flush);
    if (rc == Z_STREAM_ERROR) throw std::runtime_error("zlib compression failed");
    out_.append(chunk.data(), chunk.size() - z_->z.avail_out);
  } while (z_->z.avail_out == 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
}

void Deflater::add(const std::uint8_t* data, std::size_t size) {
  while (size > 0) {  // avail_in is 32 bits
    const std::size_t n = std::min<std::size_t>(size, 1u << 30);
    run(data, n, Z_NO_FLUSH);
    data += n;
    size -= n;
  }
}

std::string Deflater::finish() {
  run(nullptr, 0, Z_FINISH);
  return std::move(out_);
}

std::string deflate(const std::uint8_t* data, std::size_t size) {
  Deflater d;
  d.add(data, size);
  return d.finish();
}

}  // namespace tc
