#pragma once
// A PNG's image data held to what its header declares, before stb_image inflates it: stb's
// inflater grows its buffer for as long as the deflate stream runs, so 2 MB of compressed zeros
// behind a 16x16 header took 2.2 GB (issue 38). Debian's stb is a compiled library, so its
// allocator cannot be bounded from here; the stream is inflated here first, into a small buffer
// that is thrown away, and stopped as soon as it runs past the image.
#include <string>
#include <string_view>

namespace phong {

// InputError "FILE: its image data inflates to more than twice the WxH texels its header declares
// (N bytes, and a mebibyte): not read" when `bytes` is a PNG whose IDAT stream inflates past twice
// its IHDR's image (every row's filter byte, Adam7's seven passes counted) and a mebibyte. Anything else (not a PNG, a broken stream, an
// Apple CgBI file) is left to the decoder, which says what it makes of it.
void checkPngDataFitsItsHeader(std::string_view bytes, const std::string& file);

} // namespace phong
