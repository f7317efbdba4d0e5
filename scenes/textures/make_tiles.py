#!/usr/bin/env python3
"""Writes tiles.ppm, a 128x64 test texture: eight colour bands around (u), four rows of tiles
(v), a dark grout line between tiles and a white dot marking the texture's top-left corner, so
that a render shows which way u and v run. Convert to PNG (8-bit sRGB) with OpenImageIO:
    python3 make_tiles.py && oiiotool tiles.ppm -o tiles.png && rm tiles.ppm
"""
W, H = 128, 64
hues = [(220, 60, 50), (235, 150, 40), (230, 210, 60), (90, 180, 70),
        (50, 170, 170), (60, 110, 210), (130, 80, 200), (200, 80, 160)]
rows = []
for y in range(H):
    row = []
    for x in range(W):
        r, g, b = hues[x * len(hues) // W]
        shade = 1.0 - 0.15 * ((y * 4) // H)  # rows get darker towards v = 0 (the bottom)
        c = (int(r * shade), int(g * shade), int(b * shade))
        if x % 16 == 0 or y % 16 == 0:
            c = (40, 35, 30)  # grout
        if (x - 4) ** 2 + (y - 4) ** 2 <= 4:
            c = (255, 255, 255)  # top-left marker
        row.append(c)
    rows.append(row)
with open("tiles.ppm", "wb") as f:
    f.write(b"P6 %d %d 255\n" % (W, H))
    for row in rows:
        for c in row:
            f.write(bytes(c))
