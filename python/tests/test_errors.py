# the exception classes: ValueError (lct.InvalidInputError) for bad input with the C++ message,
# TypeError for unknown keywords, RuntimeError for internal failures
import numpy as np
import pytest

import lct
from lct import _lct


def test_exception_classes():
    assert issubclass(lct.InvalidInputError, ValueError)
    assert issubclass(lct.FileFormatError, lct.InvalidInputError)
    with pytest.raises(lct.InvalidInputError) as e:
        lct.mesh_2d(None, "no-such-metric")
    assert "unknown metric name 'no-such-metric'" in str(e.value)


@pytest.mark.parametrize("func, args", [
    (lct.mesh_2d, (None, "ex1")),
    (lct.optimize_2d, (np.zeros((3, 2)), [[0, 1, 2]], "uniform")),
    (lct.remesh_surface, (np.zeros((3, 3)), [[0, 1, 2]])),
    (lct.mesh_volume, (None, None, "uniform")),
    (lct.optimize_volume, (np.zeros((4, 3)), [[0, 1, 2, 3]], "uniform")),
])
def test_unknown_keyword(func, args):
    with pytest.raises(TypeError, match="unexpected keyword argument 'no_such_option'"):
        func(*args, no_such_option=1)


def test_internal_failure_is_runtime_error():
    # the binding's own consistency checks (a caller bypassing lct/__init__.py) are internal errors
    sq = [np.array([[0, 0], [1, 0], [1, 1], [0, 1.0]])]
    with pytest.raises(RuntimeError, match="internal error"):
        _lct.mesh_2d(sq, ("named", "uniform"), 1.0, {}, None)
    with pytest.raises(RuntimeError):
        _lct.mesh_2d(sq, ("named", 3), 1.0, dict(lct.OPTIONS_2D), None)


def test_ctrl_c_stops_a_run():
    # SIGINT arrives while the C++ code runs (the GIL released): the run stops at the end of the
    # current outer iteration with KeyboardInterrupt
    import os
    import signal
    import threading
    import time

    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.time()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            lct.mesh_2d(None, "ex1", metric_scale=5.9 * 30)  # about 65000 vertices: many seconds
    finally:
        timer.cancel()
    assert time.time() - t0 < 20


def test_version():
    assert lct.__version__.count(".") == 2
    assert lct.cgal_version.startswith(("5.", "6."))
