#pragma once
// Decoders for the encodings that vessel and image files embed: base64 and zlib.
// Every decoder is bounded: it never produces more than the caller's limit.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tc {

// Decodes base64, skipping ASCII white space; throws InputError "<context>: bad base64 ..."
// naming the character offset of the first invalid character.
std::vector<std::uint8_t> decodeBase64(std::string_view text, const std::string& context);

// Number of bytes that base64 text of `chars` non-space characters decodes to, at most.
std::uint64_t base64DecodedBound(std::uint64_t chars);

// Inflates a complete zlib stream that must decode to exactly `expectedBytes` bytes.
std::vector<std::uint8_t> inflateExactly(const std::uint8_t* data, std::size_t size,
                                         std::uint64_t expectedBytes, const std::string& context);

// Inflates a zlib stream into out[0..outBytes), which it must fill exactly.
void inflateInto(const std::uint8_t* data, std::size_t size, std::uint8_t* out,
                 std::uint64_t outBytes, const std::string& context);

// The same, pulling compressed input from `nextChunk`, which sets its argument to the next
// chunk and returns its size (0 at the end of the input).
void inflateStreamInto(const std::function<std::size_t(const std::uint8_t*&)>& nextChunk, std::uint8_t* out,
                       std::uint64_t outBytes, const std::string& context);

// The zlib stream of data[0..size) in one call (a Deflater fed once).
std::string deflate(const std::uint8_t* data, std::size_t size);

// A zlib stream built piece by piece, so that a large image is compressed a slice at a time
// without its whole uncompressed copy in memory.
class Deflater {
 public:
  Deflater();
  ~Deflater();
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
  void add(const std::uint8_t* data, std::size_t size);
  std::string finish();  // the whole stream; the deflater is spent

 private:
  void run(const std::uint8_t* data, std::size_t size, int flush);
  struct Stream;
  std::unique_ptr<Stream> z_;
  std::string out_;
};

}  // namespace tc
