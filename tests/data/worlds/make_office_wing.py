#!/usr/bin/env python3
"""Writes office_wing.obj: a building none of Vantage's code was developed on, for the unseen-world check of the
next-best-view planner (issue 5). An open-plan office (16 x 6 m), a meeting wing (6 x 7.8 m) and a store room
(4 x 3 m) off it through 1.1 m doorways, 3 m high; a duct and pipes under the ceiling, columns, a beam, windows,
desks, a table and cabinets. Boxes and octagonal prisms; group names carry the classes (Vantage's mesh reader maps
the keywords wall, floor, ceiling, column, beam, window, duct, pipe, desk, table, cabinet). Run it to regenerate."""
import math
import os

H = 3.0    # storey height
T = 0.2    # wall thickness
DOOR_W, DOOR_H = 1.1, 2.1

vertices = []
groups = []  # (name, [faces as 1-based vertex index lists])


def box(name, x0, y0, z0, x1, y1, z1):
    base = len(vertices)
    for z in (z0, z1):
        for y in (y0, y1):
            for x in (x0, x1):
                vertices.append((x, y, z))
    v = lambda i: base + i + 1
    faces = [
        [v(0), v(2), v(3), v(1)],  # bottom
        [v(4), v(5), v(7), v(6)],  # top
        [v(0), v(1), v(5), v(4)],  # y0
        [v(2), v(6), v(7), v(3)],  # y1
        [v(0), v(4), v(6), v(2)],  # x0
        [v(1), v(3), v(7), v(5)],  # x1
    ]
    groups.append((name, faces))


def floor_quad(name, x0, y0, x1, y1):
    """A floor is one upward surface: the simulator finds free floor as the first surface up from below the model."""
    base = len(vertices)
    vertices.extend([(x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0)])
    groups.append((name, [[base + 1, base + 2, base + 3, base + 4]]))


def prism(name, axis, a, b, centre_u, centre_z, radius, sides=8):
    """A horizontal cylinder approximated by a prism along `axis` ('x' or 'y') from a to b."""
    base = len(vertices)
    for s in (a, b):
        for k in range(sides):
            ang = 2 * math.pi * (k + 0.5) / sides
            u = centre_u + radius * math.cos(ang)
            z = centre_z + radius * math.sin(ang)
            vertices.append((s, u, z) if axis == "x" else (u, s, z))
    v = lambda i: base + i + 1
    faces = [[v(k), v((k + 1) % sides), v(sides + (k + 1) % sides), v(sides + k)] for k in range(sides)]
    faces.append([v(k) for k in reversed(range(sides))])
    faces.append([v(sides + k) for k in range(sides)])
    groups.append((name, faces))


def wall(name, axis, a0, a1, t0, t1, openings):
    """A wall running along `axis` ('x' or 'y') from a0 to a1, thickness t0..t1 across it, with openings
    (kind, start, end, sill, head) along it."""
    def piece(suffix, s0, s1, z0, z1, c0=t0, c1=t1):
        if axis == "x":
            box(name + suffix, s0, c0, z0, s1, c1, z1)
        else:
            box(name + suffix, c0, s0, z0, c1, s1, z1)

    cursor = a0
    for kind, start, end, sill, head in sorted(openings, key=lambda o: o[1]):
        if start > cursor:
            piece("", cursor, start, 0.0, H)
        if sill > 0:
            piece("", start, end, 0.0, sill)
        piece("", start, end, head, H)
        if kind == "window":
            mid = (t0 + t1) / 2
            piece(" window glazing", start, end, sill, head, mid - 0.01, mid + 0.01)
        cursor = end
    if cursor < a1:
        piece("", cursor, a1, 0.0, H)


def door(start):
    return ("door", start, start + DOOR_W, 0.0, DOOR_H)


def window(start, width, sill=0.9, head=2.1):
    return ("window", start, start + width, sill, head)


# Rooms (interiors): office A x 0..16, y 0..6; store C x 0..4, y 6.2..9.2; wing B x 10..16, y 6.2..14.
for name, (x0, y0, x1, y1) in {"office": (0, 0, 16, 6), "store": (0, 6.2, 4, 9.2), "wing": (10, 6.2, 16, 14)}.items():
    floor_quad(f"{name} floor", x0 - T, y0 - T, x1 + T, y1 + T)
    box(f"{name} ceiling slab", x0 - T, y0 - T, H, x1 + T, y1 + T, H + 0.3)

wall("office south wall", "x", -T, 16 + T, -T, 0.0, [window(3.0, 2.0), window(9.0, 2.0)])
wall("office north wall", "x", -T, 16 + T, 6.0, 6.2, [door(1.5), door(12.0)])
wall("west wall", "y", -T, 9.2 + T, -T, 0.0, [window(2.0, 1.5)])
wall("east wall", "y", -T, 14 + T, 16.0, 16 + T, [window(9.0, 2.5)])
wall("store north wall", "x", -T, 4 + T, 9.2, 9.2 + T, [])
wall("store east wall", "y", 6.2, 9.2 + T, 4.0, 4 + T, [])
wall("wing west wall", "y", 6.2, 14 + T, 10 - T, 10.0, [])
wall("wing north wall", "x", 10 - T, 16 + T, 14.0, 14 + T, [window(12.0, 2.0)])

# Structure inside: two columns in the office, a downstand beam across the wing.
box("office column 1", 5.8, 4.3, 0.0, 6.2, 4.7, H)
box("office column 2", 10.8, 4.3, 0.0, 11.2, 4.7, H)
box("wing beam", 10.0, 9.85, 2.6, 16.0, 10.15, H)

# MEP under the ceiling: a supply duct along the office, pipes along the office and down the wing.
box("office supply duct", 0.0, 2.6, 2.45, 16.0, 3.2, 2.85)
prism("office sprinkler pipe", "x", 0.0, 16.0, 5.5, 2.75, 0.05)
prism("wing heating pipe flow", "y", 6.2, 14.0, 15.2, 2.7, 0.06)
prism("wing heating pipe return", "y", 6.2, 14.0, 15.5, 2.7, 0.06)

# Furniture: desks in the office, a meeting table in the wing, cabinets in the store.
for i, (x, y) in enumerate([(2.0, 1.0), (2.0, 4.2), (8.0, 1.0), (13.5, 1.0), (13.5, 3.6)]):
    box(f"desk {i + 1}", x, y, 0.0, x + 1.6, y + 0.8, 0.75)
box("meeting table", 11.8, 11.0, 0.0, 14.2, 12.2, 0.75)
box("store cabinet 1", 0.0, 6.6, 0.0, 0.5, 8.4, 2.0)
box("store cabinet 2", 3.4, 8.6, 0.0, 4.0, 9.2, 1.2)

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "office_wing.obj")
with open(out, "w") as f:
    f.write("# office_wing: generated by make_office_wing.py (see there); z up, metres\n")
    for x, y, z in vertices:
        f.write(f"v {x:.4f} {y:.4f} {z:.4f}\n")
    for name, faces in groups:
        f.write(f"g {name.replace(' ', '_')}\n")
        for face in faces:
            f.write("f " + " ".join(str(i) for i in face) + "\n")
print(f"wrote {out}: {len(vertices)} vertices, {sum(len(fs) for _, fs in groups)} faces")
