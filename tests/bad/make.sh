#!/usr/bin/env bash
# Writes the binary files of the malformed-input catalogue (TGA images, RAW height maps and
# binary garbage). The outputs are checked in; run this again after changing it.
set -euo pipefail
cd "$(dirname "$0")"

byte() { printf "\\x$(printf %02x "$1")"; }
le16() { byte $(($1 & 255)); byte $(($1 >> 8)); }
# tga_header TYPE WIDTH HEIGHT BPP [COLOURMAPTYPE COLOURMAPLENGTH COLOURMAPBITS]
tga_header() {
  byte 0; byte "${5:-0}"; byte "$1"; le16 0; le16 "${6:-0}"; byte "${7:-0}"
  le16 0; le16 0; le16 "$2"; le16 "$3"; byte "$4"; byte 0
}
# fill N: N grey bytes
fill() { head -c "$1" /dev/zero | tr '\000' '\200'; }
# tga FILE WIDTH HEIGHT: a valid 24-bit uncompressed image
tga() { { tga_header 2 "$2" "$3" 24; fill $(($2 * $3 * 3)); } > "$1"; }
# A PNG signature and chunk header: binary data with NUL bytes, seen when files get mixed up.
garbage() { printf '\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x01\x00\x00\x00\x01\x00\x08\x06\x00\x00\x00\x5c\x72\xa8\x66' > "$1"; }

for d in 25-unknown-texture-id 30-duplicate-texture-id 35-num-textures-2-with-1 \
         70-texture-unknown-wrap 71-texture-unknown-filter; do
  tga "$d/tex.tga" 2 2
done

# 05: 10 of the header's 18 bytes.
tga_header 2 2 2 24 > 05-tga-truncated-header/tex.tga
truncate -s 10 05-tga-truncated-header/tex.tga
# 06: 2x2 24-bit needs 12 bytes of pixels; 6 are there.
{ tga_header 2 2 2 24; fill 6; } > 06-tga-truncated-pixels/tex.tga

garbage 07-sm-binary-garbage/SM.txt
garbage 08-rm-binary-garbage/RM.txt
garbage 09-nfg-binary-garbage/tri.nfg

fill 16 > 28-unknown-heightmap-id/h.raw

# 48: a folder of faces with 5.tga missing.
mkdir -p 48-missing-cube-face/sky
for f in 0 1 2 3 4; do tga "48-missing-cube-face/sky/$f.tga" 2 2; done

# 52: type 1, colour-mapped: 2 map entries of 24 bits, 8-bit indices.
{ tga_header 1 2 2 8 1 2 24; fill 6; fill 4; } > 52-tga-colour-mapped/tex.tga
# 53: type 3, greyscale, 8 bits.
{ tga_header 3 2 2 8; fill 4; } > 53-tga-greyscale/tex.tga
# 54: type 2 with 16 bits per pixel.
{ tga_header 2 2 2 16; fill 8; } > 54-tga-16-bit/tex.tga
# 55: the header says 64x64 24-bit (12288 bytes); 100 bytes follow.
{ tga_header 2 64 64 24; fill 100; } > 55-tga-size-disagrees/tex.tga
# 56: RLE 2x2 (4 pixels); one run packet of 5 pixels.
{ tga_header 10 2 2 24; byte $((0x80 | 4)); fill 3; } > 56-tga-rle-overrun/tex.tga

# 57: a cross image must be 4:3 (faces of w/4 = h/3); this one is 8x8.
tga 57-cube-cross-not-4x3/cross.tga 8 8
# 58: five 2x2 faces and one 4x4.
tga 58-cube-face-sizes-differ/f2.tga 2 2
tga 58-cube-face-sizes-differ/f4.tga 4 4

# 59: 10 bytes is no square of heights.
fill 10 > 59-heightmap-raw-not-square/h.raw

garbage 75-shader-binary-garbage/s.vs

# 81: SM.txt saved as UTF-16 (little-endian, with its byte order mark), as Windows editors may.
{ printf '\xff\xfe'; s=$'#Objects: 1\r\nID 0\r\nMODEL 0\r\nSHADER 0\r\n'
  for ((i = 0; i < ${#s}; i++)); do printf '%s\x00' "${s:i:1}"; done; } > 81-sm-utf16/SM.txt
# 82: binary data without NUL bytes (the start of a JPEG file).
printf '\xff\xd8\xff\xe0\x01\x10JFIF\x01\x01\x01\x48\x48\xff\xdb\x43\x03\x02\x02\n' > 82-rm-control-bytes/RM.txt
# 83: RLE 2x2; a raw packet of 4 pixels (12 bytes) with 6 bytes left.
{ tga_header 10 2 2 24; byte 3; fill 6; } > 83-tga-rle-truncated/tex.tga
# 90: width 0.
{ tga_header 2 0 2 24; fill 12; } > 90-tga-zero-width/tex.tga
# 111: a 2 x 2 height map given as a model.
printf '\001\002\003\004' > 111-height-map-model-scale-twice/h.raw
