"""3-vectors as Python lists, for the measuring scripts (no numpy needed)."""
import math


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def unit(a):
    """a scaled to length 1; None for (near) zero."""
    n = math.sqrt(dot(a, a))
    return [x / n for x in a] if n > 1e-12 else None
