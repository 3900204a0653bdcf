/* UTF-8 decoding (utf8.h). */
#include "utf8.h"

bool utf8_next(const char *s, size_t n, size_t *pos, uint32_t *cp)
{
    const unsigned char *b = (const unsigned char *)s + *pos;
    size_t left = n - *pos;
    unsigned c = b[0];
    size_t extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : 4;
    static const uint32_t least[] = { 0, 0x80, 0x800, 0x10000 };
    if (extra < 4 && extra < left) {
        uint32_t v = extra ? c & (0x3fu >> extra) : c;
        size_t k = 1;
        for (; k <= extra && (b[k] & 0xc0) == 0x80; k++)
            v = v << 6 | (b[k] & 0x3fu);
        if (k > extra && v >= least[extra] && v <= 0x10ffff && !(v >= 0xd800 && v <= 0xdfff)) {
            *cp = v;
            *pos += extra + 1;
            return true;
        }
    }
    *cp = 0xfffd;
    *pos += 1;
    return false;
}
