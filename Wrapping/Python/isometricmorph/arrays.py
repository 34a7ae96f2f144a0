# SPDX-License-Identifier: BSD-3-Clause
"""The morph on numpy arrays, for scripts that hold arrays, not pipelines.

    import numpy as np
    from isometricmorph import Morph, morph_points

    middle = morph_points(source, target, triangles, 0.5)   # one pose
    morph = Morph(source, target, triangles)                 # many poses
    frames = [morph(t) for t in np.linspace(0, 1, 21)]

`source` and `target` are (n, 3) point arrays of two poses of one mesh
(point i of one is point i of the other), `triangles` an (m, 3) array of
point indices; an (m, 2) array of bones morphs a skeleton instead. The
result is an (n, 3) array of the dtype of `source` (float32 stays float32,
anything else is float64), equal to what vtkIsometricMorph gives on the same
polydata. Settings are vtkIsometricMorph's, by name:
`Morph(s, t, tri, Method="DeformationGradient", RefinementIterations=30)`.
A morph the filter refuses raises RuntimeError with the filter's message,
which names the offending point or cell.
"""
import numpy as np

from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_ID_TYPE, VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from .IsometricMorphFilters import vtkIsometricMorph

# Enumerated settings may be given by the names the ParaView panel shows.
_NAMED = {
    "Method": {"ShapeSpace": vtkIsometricMorph.SHAPE_SPACE, "Linear": vtkIsometricMorph.LINEAR,
               "DeformationGradient": vtkIsometricMorph.DEFORMATION_GRADIENT,
               "Refined": vtkIsometricMorph.REFINED},
    "Reconstruction": {"LeastSquares": vtkIsometricMorph.LEAST_SQUARES, "Paper": vtkIsometricMorph.PAPER},
    "StitchingWeights": {"Uniform": vtkIsometricMorph.UNIFORM_WEIGHTS, "Area": vtkIsometricMorph.AREA_WEIGHTS,
                         "Cotangent": vtkIsometricMorph.COTANGENT_WEIGHTS},
    "ArcWeights": {"DihedralChange": vtkIsometricMorph.DIHEDRAL_CHANGE, "Stable": vtkIsometricMorph.STABLE},
}


def _points(name, values):
    a = np.asarray(values)
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError("%s: expected an (n, 3) array of points, got shape %s" % (name, a.shape))
    if not (np.issubdtype(a.dtype, np.integer) or np.issubdtype(a.dtype, np.floating)):
        raise ValueError("%s: expected real numbers, got %s" % (name, a.dtype))
    return np.ascontiguousarray(a, dtype=np.float32 if a.dtype == np.float32 else np.float64)


def _polydata(points, cells):
    pts = vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(points, deep=True))
    per = cells.shape[1]
    offsets = np.arange(0, per * len(cells) + 1, per, dtype=np.int64)
    array = vtkCellArray()
    array.SetData(numpy_support.numpy_to_vtk(offsets, deep=True, array_type=VTK_ID_TYPE),
                  numpy_support.numpy_to_vtk(cells.ravel(), deep=True, array_type=VTK_ID_TYPE))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    if per == 3:
        pd.SetPolys(array)
    else:
        pd.SetLines(array)
    return pd


class Morph:
    """The morph between two poses, evaluated at any t in [0, 1] by calling
    it. The set-up (encoding, factorisations) is done once, at the first
    call, and kept for the following ones."""

    def __init__(self, source, target, triangles, **settings):
        s, t = _points("source", source), _points("target", target)
        if s.shape != t.shape:
            raise ValueError("target: %d points, the source has %d" % (len(t), len(s)))
        cells = np.asarray(triangles)
        if cells.ndim != 2 or cells.shape[1] not in (2, 3) or not np.issubdtype(cells.dtype, np.integer):
            raise ValueError("triangles: expected an (m, 3) integer array (or (m, 2) bones), got shape %s of %s"
                             % (cells.shape, cells.dtype))
        # Checked before the cast to int64, which would wrap huge unsigned ids.
        bad = np.flatnonzero(((cells < 0) | (cells >= len(s))).any(axis=1))
        if len(bad):
            raise ValueError("triangles: row %d refers to point %d, outside 0..%d"
                             % (bad[0], next(p for p in cells[bad[0]] if not 0 <= p < len(s)), len(s) - 1))
        cells = np.ascontiguousarray(cells, dtype=np.int64)
        self._filter = vtkIsometricMorph()
        self._filter.SetInputData(_polydata(s, cells))
        self._filter.SetTargetData(_polydata(t, cells))
        for key, value in settings.items():
            setter = getattr(self._filter, "Set" + key, None)
            if setter is None:
                raise TypeError("vtkIsometricMorph has no setting %r" % key)
            names = _NAMED.get(key)
            if names and isinstance(value, str):
                if value not in names:
                    raise ValueError("%s: %r is not one of %s" % (key, value, sorted(names)))
                value = names[value]
            elif names and value not in names.values():
                # VTK would clamp it silently to another choice.
                raise ValueError("%s: %r is not one of %s" % (key, value, sorted(names)))
            setter(value)
        self._errors = []

        @calldata_type(VTK_STRING)
        def keep(caller, event, message):
            self._errors.append(message.strip())

        self._filter.AddObserver(vtkCommand.ErrorEvent, keep)

    @property
    def filter(self):
        """The vtkIsometricMorph underneath (its output is the last pose made)."""
        return self._filter

    def __call__(self, t):
        """The pose at t, an (n, 3) array."""
        if not 0.0 <= t <= 1.0:
            raise ValueError("t = %r is outside [0, 1]" % (t,))
        if self._errors:
            self._filter.Modified()  # a refused morph is tried again, and says why again
        del self._errors[:]
        self._filter.SetMorphTime(float(t))
        self._filter.Update()
        out = self._filter.GetOutput()
        if self._errors or out.GetPoints() is None:
            message = "; ".join(self._errors) or "vtkIsometricMorph gave no points"
            self._errors = [message]  # kept, so that the next call runs the filter again
            raise RuntimeError(message)
        return numpy_support.vtk_to_numpy(out.GetPoints().GetData()).copy()


def morph_points(source, target, triangles, t, **settings):
    """The pose at t between `source` and `target` (see the module's notes)."""
    return Morph(source, target, triangles, **settings)(t)
