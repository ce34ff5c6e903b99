#pragma once
// An std::istream over bytes already in memory, without copying them: tinyobjloader reads
// streams, and the file was read once (capped) by readInputFile.
#include <istream>
#include <streambuf>
#include <string_view>

namespace phong {

class MemoryStreamBuffer : public std::streambuf {
public:
    explicit MemoryStreamBuffer(std::string_view bytes) {
        char* begin = const_cast<char*>(bytes.data()); // read-only: the get area is never written
        setg(begin, begin, begin + bytes.size());
    }
};

class MemoryStream : private MemoryStreamBuffer, public std::istream {
public:
    explicit MemoryStream(std::string_view bytes) : MemoryStreamBuffer(bytes), std::istream(this) {}
};

} // namespace phong
