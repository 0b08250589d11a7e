// CheckedStream: see checked_stream.hpp.
#include "io/checked_stream.hpp"

#include <unistd.h>

#include <algorithm>
#include <climits>
#include <streambuf>
#include <string_view>
#include <vector>

namespace dynalist::io {

namespace {
constexpr std::size_t kBufferSize = std::size_t{1} << 16;
}

// The put area is a vector; when it is full it goes to the file (seekable) or grows (held).
class CheckedStream::Buffer : public std::streambuf {
 public:
  explicit Buffer(std::filesystem::path path) : file_(std::move(path)), area_(kBufferSize) {
    reset_area(0);
  }

  long long commit() {
    write_out();
    const off_t at = file_.seekable() ? ::lseek(file_.fd(), 0, SEEK_CUR) : -1;
    return static_cast<long long>(at);
  }
  void finish() {
    write_out();
    file_.finish();
  }
  const CheckedFile& file() const { return file_; }

 protected:
  int_type overflow(int_type c) override {
    make_room(1);
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const auto count = static_cast<std::size_t>(n);
    if (count > static_cast<std::size_t>(epptr() - pptr())) make_room(count);
    std::copy(s, s + count, pptr());
    advance(count);
    return n;
  }

  // std::ostream::flush: a commit, so that nothing written is lost to a later failure.
  int sync() override {
    write_out();
    return 0;
  }

 private:
  std::size_t used() const { return static_cast<std::size_t>(pptr() - pbase()); }

  void reset_area(std::size_t keep) {
    setp(area_.data(), area_.data() + area_.size());
    advance(keep);
  }

  void advance(std::size_t n) {  // pbump takes an int
    for (; n > INT_MAX; n -= INT_MAX) pbump(INT_MAX);
    pbump(static_cast<int>(n));
  }

  // Room for n more bytes: the buffer goes to a seekable file; otherwise (or for a write
  // larger than the buffer) it grows.
  void make_room(std::size_t n) {
    if (file_.seekable()) write_out();
    if (used() + n <= area_.size()) return;
    const std::size_t keep = used();
    area_.resize(std::max(area_.size() * 2, keep + n));
    reset_area(keep);
  }

  void write_out() {
    if (used() == 0) return;
    file_.write(std::string_view(pbase(), used()));
    if (area_.size() > kBufferSize) {  // a held step is gone: do not keep its memory
      area_.assign(kBufferSize, '\0');
      area_.shrink_to_fit();
    }
    reset_area(0);
  }

  CheckedFile file_;
  std::vector<char> area_;
};

CheckedStream::CheckedStream(std::filesystem::path path)
    : std::ostream(nullptr), buffer_(std::make_unique<Buffer>(std::move(path))) {
  rdbuf(buffer_.get());
  exceptions(std::ios::badbit);
}

CheckedStream::~CheckedStream() = default;

long long CheckedStream::commit() {
  return buffer_->commit();
}

void CheckedStream::finish() {
  buffer_->finish();
}

const CheckedFile& CheckedStream::file() const {
  return buffer_->file();
}

}  // namespace dynalist::io
