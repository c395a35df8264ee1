"""The numbers the thesis (../shared/thesis.txt, chapter 4) reports, transcribed once here.
These are the claims; everything measured comes from the results CSVs.

Model mapping: the thesis' bunny is a closed one (FAST needs a 2-manifold), so it is compared
with bunny-closed.obj, in Table 4.1 and in the dynamic simulation of Table 4.2 alike.
Method mapping: the thesis' "our method" is the suite's `rssca`, its FAST the FAST-like `fast`.
Frame set: the thesis' benchmark is shoot-1 (scenario.md); the claims are compared there.
Table 4.2 of the thesis swaps two cells against its text (it lists FAST's torus knot worst
time as bunny's average); the text's values are used: torus knot FAST 17.88 ms average,
363.23 ms worst; bunny FAST 20.8 ms average, 299.76 ms worst."""

# Table 4.1 (a), ms; (b), MB. Methods: rssca ("our method"), fast.
SHOOT = {
    "torusknot.obj": dict(name="torus knot", rssca_avg=5.09, rssca_worst=13.19, fast_avg=10.13, fast_worst=103.3,
                          rssca_mb=11.5, fast_mb=39, triangles=35000, hulls=4888, speedup_text=2.0),
    "armadillo.obj": dict(name="armadillo", rssca_avg=6.6, rssca_worst=30.8, fast_avg=14.46, fast_worst=102.8,
                          rssca_mb=14.5, fast_mb=50, triangles=43000, hulls=10278, speedup_text=2.19),
    "bunny-closed.obj": dict(name="bunny", rssca_avg=5.56, rssca_worst=15.7, fast_avg=21.4, fast_worst=296.4,
                             rssca_mb=22.5, fast_mb=86, triangles=70000, hulls=16673, speedup_text=3.8),
    "golf.obj": dict(name="golf ball", rssca_avg=4.25, rssca_worst=8.0, fast_avg=10.6, fast_worst=300.0,
                     rssca_mb=3.3, fast_mb=19, triangles=10000, hulls=4117, speedup_text=2.5),
}
# Section 4.2: RSS-CA alone on the non-manifold models.
NONMANIFOLD = {
    "teapot.obj": dict(name="teapot", rssca_avg=5.4, rssca_worst=16.0, triangles=32000),
    "dragon.ply": dict(name="dragon", rssca_avg=5.4, rssca_worst=17.0, triangles=47000),
    "car.stl": dict(name="car", rssca_avg=7.5, rssca_worst=26.0, triangles=57000),
}
# Table 4.2 and section 4.3 (dynamic simulation), ms.
DROP = {
    "torusknot.obj": dict(name="torus knot", rssca_avg=8.13, rssca_worst=28.6, fast_avg=17.88, fast_worst=363.23,
                          speedup_text=2.2),
    "bunny-closed.obj": dict(name="bunny", rssca_avg=7.6, rssca_worst=39.4, fast_avg=20.8, fast_worst=299.76,
                      speedup_text=2.7),
}
# The suite's methods and frame set that stand for the thesis' (see the docstring).
METHOD = "rssca"
FAST_METHOD = "fast"
SHOOT_SET = "shoot-1"
# The summary claims of chapter 4 / 5 as the issue states them.
SPEEDUP_RANGE = (2.0, 3.8)
MEMORY_RANGE = (3.0, 4.0)
MACHINE = "Intel P4 2.8 GHz, 512 MB"


def pretty(model):
    """A model's name for tables: the file name without its extension (bunny-closed keeps its suffix)."""
    return model.rsplit(".", 1)[0]
