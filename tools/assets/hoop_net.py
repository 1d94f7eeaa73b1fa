#!/usr/bin/env python3
"""Writes assets/nets/hoop_net.obj: a basketball net as a quad mesh of
diamonds, the way a real net is knotted (strings running in helices both ways
from the rim's loops down), with a triangle between each two loops at the
rim and at the bottom. +y up, metres, the rim's centre line at the origin:
12 loops on a 0.2375 m radius (a 45.7 cm rim's inside plus its 9 mm rod),
narrowing to 0.15 m over 0.42 m in 8 rows of knots.

Run: python3 tools/assets/hoop_net.py > assets/nets/hoop_net.obj
"""
import math

LOOPS, ROWS = 12, 8          # knots around; rows below the rim's
TOP_R, BOTTOM_R, LENGTH = 0.2375, 0.15, 0.42


def knot(row, k):
    """Row `row` (0 at the rim), knot k: rows alternate half a loop round."""
    t = row / ROWS
    r = TOP_R + t * (BOTTOM_R - TOP_R)
    a = 2 * math.pi * (k + 0.5 * (row % 2)) / LOOPS
    return (r * math.cos(a), -t * LENGTH, r * math.sin(a))


def index(row, k):
    return row * LOOPS + k % LOOPS + 1  # OBJ counts from 1


def main():
    print("# swish: a basketball net of diamonds (tools/assets/hoop_net.py)")
    for row in range(ROWS + 1):
        for k in range(LOOPS):
            print("v %.6f %.6f %.6f" % knot(row, k))
    # Neighbours of (row, k) one row down: below-left and below-right.
    def below(row, k):
        return (k - 1, k) if row % 2 == 0 else (k, k + 1)
    for k in range(LOOPS):  # the rim's triangles: two loops and the knot between them below
        left, right = below(0, k + 1)
        print("f %d %d %d" % (index(0, k), index(1, left), index(0, k + 1)))
    for row in range(ROWS - 1):  # the diamonds: top, left, bottom, right
        for k in range(LOOPS):
            left, right = below(row, k)
            print("f %d %d %d %d" % (index(row, k), index(row + 1, left), index(row + 2, k), index(row + 1, right)))
    for k in range(LOOPS):  # the bottom's triangles
        row = ROWS - 1
        left, right = below(row, k)
        print("f %d %d %d" % (index(row, k), index(row + 1, left), index(row + 1, right)))


main()
