#pragma once
// A block cast with loopback, kept for replay while only the rays' ends change: cine playback
// redraws the flow lines every frame, and the anatomy's rays stop at the new lines' depths, but
// the camera, the volume and the mode stay. Each pixel's ray is walked once to the box's end and
// the accumulator's state is kept after every sample that changed it; a frame with other ray ends
// then takes, for each pixel, the state after the last such sample before its end. That is
// exactly the state a walk stopped there reaches (the same samples in the same order, each step
// long), so a replayed frame has the same bits as one cast afresh. Any change to what the cast
// reads besides the ray ends (the key) casts afresh.
#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>
#include <type_traits>
#include <vector>

namespace tc {

class BoxReplay {
 public:
  // How a pixel's uncut ray ended.
  enum class Kind : std::uint8_t {
    Miss,       // outside the box: the pixel stays cleared
    Nothing,    // no structure: nothing rendered whatever the end
    Exit,       // left the structure at sample `exit`: rendered from there, for ends past it
    EndInside,  // ended inside the structure: rendered only when the ray is not cut short
    Uncached,   // not kept (the store was full): cast afresh every frame
  };
  struct Pixel {
    double t0 = 0, t1 = 0;  // the ray's stretch in the box, uncut
    Kind kind = Kind::Miss;
    std::int32_t exit = 0;
    std::uint32_t first = 0, count = 0;  // its states in its tile's store
  };

  // What a cast reads besides the ray ends, as words compared bit for bit (NaN equals NaN).
  struct Key {
    std::vector<std::uint64_t> words;
    std::shared_ptr<const void> pinned[2];  // held so that the addresses in `words` stay theirs
    void add(double v) { words.push_back(bits(v)); }
    void add(std::int64_t v) { words.push_back(static_cast<std::uint64_t>(v)); }
    void add(const void* p) { words.push_back(reinterpret_cast<std::uintptr_t>(p)); }
    bool operator==(const Key& o) const { return words == o.words; }
    static std::uint64_t bits(double v) {
      std::uint64_t b;
      std::memcpy(&b, &v, sizeof b);
      return b;
    }
  };

  bool holds(const Key& k) const { return valid_ && key_ == k; }
  // Whether a cast with this key should record: only the second cast in a row with it (the
  // first of cine playback's still frames). Recording walks every ray to the box's end and
  // costs more than a plain cast, which a camera being dragged should not pay every frame.
  bool worthRecording(const Key& k) {
    if (seen_ == k) return true;
    seen_ = k;
    return false;
  }
  // Starts recording a cast of `pixels` pixels in `tiles` tiles, with states of `stateBytes`.
  void begin(Key k, std::size_t pixels, std::size_t tiles, std::size_t stateBytes) {
    key_ = std::move(k);
    valid_ = false;
    pixels_.assign(pixels, Pixel{});
    stores_.resize(tiles);
    for (auto& s : stores_) s.clear();
    entryBytes_ = 8 + (stateBytes + 7) / 8 * 8;
    held_ = 0;
  }
  void finish() { valid_ = true; }
  void forget() { valid_ = false, key_ = {}, seen_ = {}; }

  // The memory the kept cast takes.
  std::size_t bytes() const {
    std::size_t b = pixels_.capacity() * sizeof(Pixel);
    for (const auto& s : stores_) b += s.capacity();
    return b;
  }

  Pixel& pixel(std::size_t i) { return pixels_[i]; }
  const Pixel& pixel(std::size_t i) const { return pixels_[i]; }

  // What the states may hold (a store may reserve up to twice what it holds; the pixels'
  // records take 32 bytes each besides); the pixels after the budget is spent are cast afresh
  // every frame. A 500x500 cine of the flow phantom keeps some 40 MB of states, the carotid's 45.
  void setBudget(std::size_t bytes) { budgetBytes_ = bytes; }
  // Whether the states have reached the budget: the next pixels are not kept.
  bool full() const { return held_.load(std::memory_order_relaxed) >= budgetBytes_; }
  // Counts a pixel's states, once it is walked (one atomic add a pixel, not a state).
  void held(std::uint32_t states) { held_.fetch_add(states * entryBytes_, std::memory_order_relaxed); }
  // A state after sample k, appended to a tile's store (one thread per tile).
  template <class State>
  void keep(std::size_t tile, std::int32_t k, const State& s) {
    static_assert(std::is_trivially_copyable_v<State>);
    std::vector<unsigned char>& store = stores_[tile];
    const std::size_t at = store.size();
    store.resize(at + entryBytes_);
    std::memcpy(store.data() + at, &k, sizeof k);
    std::memcpy(store.data() + at + 8, &s, sizeof s);
  }
  std::uint32_t kept(std::size_t tile) const { return static_cast<std::uint32_t>(stores_[tile].size() / entryBytes_); }
  // The last of a pixel's states after a sample before `end`; false if there is none.
  template <class State>
  bool stateBefore(std::size_t tile, const Pixel& p, std::int32_t end, State& out) const {
    const unsigned char* base = stores_[tile].data() + static_cast<std::size_t>(p.first) * entryBytes_;
    for (std::uint32_t j = p.count; j-- > 0;) {
      std::int32_t k;
      std::memcpy(&k, base + j * entryBytes_, sizeof k);
      if (k < end) {
        std::memcpy(&out, base + j * entryBytes_ + 8, sizeof out);
        return true;
      }
    }
    return false;
  }

 private:
  Key key_, seen_;
  bool valid_ = false;
  std::vector<Pixel> pixels_;
  std::vector<std::vector<unsigned char>> stores_;
  std::size_t entryBytes_ = 8;
  std::size_t budgetBytes_ = std::size_t{256} << 20;
  std::atomic<std::size_t> held_{0};
};

}  // namespace tc
