"""rotateTank.py case angle [d0]

Rotate the still-water tank of tutorials/hydrostaticTank (copied into case)
together with its gravity by angle degrees about the origin, anticlockwise
in the x-z plane: constant/geometryDict gets the rotated wall polyline and
the rotated water as a polygon, constant/g the rotated gravity.  The
particle lattice stays aligned with x and z, so that the walls cut it at
the given angle.  d0 (optional) replaces the particle spacing."""
import math
import sys

case, angle = sys.argv[1], float(sys.argv[2])
d0 = float(sys.argv[3]) if len(sys.argv) > 3 else 0.01
H, W, top = 0.4, 0.6, 0.6
c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))


def rot(x, z):
    return "(%.12g 0 %.12g)" % (c*x - s*z, s*x + c*z)


header = """FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "constant";
    object      %s;
}
"""
walls = " ".join(rot(*p) for p in ((0, top), (0, 0), (W, 0), (W, top)))
water = " ".join(rot(*p) for p in ((0, 0), (W, 0), (W, H), (0, H)))
with open(case + "/constant/geometryDict", "w") as f:
    f.write(header % ("dictionary", "geometryDict"))
    f.write("""
// tutorials/hydrostaticTank rotated by %g degrees (tests/tools/rotateTank.py)
H               %g;
d0              %g;

walls
{
    tank
    {
        points      (%s);
        condition   noSlip;
    }
}

fluid
{
    water
    {
        type        polygon;
        points      (%s);
    }
}
""" % (angle, H, d0, walls, water))

with open(case + "/constant/g", "w") as f:
    f.write(header % ("uniformDimensionedVectorField", "g"))
    f.write("""
dimensions      [0 1 -2 0 0 0 0];
value           (%.12g 0 %.12g);
""" % (9.81*s, -9.81*c))
