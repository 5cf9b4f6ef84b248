"""The VTK objects of the pure-Python filter's outputs, filled from numpy
arrays in one block copy and reused between updates, as the C++ filter does
(Filters/Geodesic/vtkSurfaceGeodesicOutputReuse.h). An update that only moves
the end points makes a path of a few dozen points, and making its VTK objects
(numpy_support.numpy_to_vtk is about 8 us an array; a vtkPolyData, vtkPoints
or vtkCellArray 5-13 us) was most of the filter's fixed cost per update
(issue 27). The pipeline empties the outputs before every RequestData; an
OutputReuse keeps what it gave the last outputs and gives it again, refilled,
when nobody else holds it: no other VTK object (its reference count) and no
Python variable or numpy view (the wrapper's reference count)."""
import sys

import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray


class _Kept:
    """A VTK object given to the last output, its VTK reference count when
    nobody else held it, and its numpy dtype (for an array)."""
    __slots__ = ("obj", "count", "dtype")

    def __init__(self, obj, dtype=None):
        self.obj, self.dtype = obj, dtype
        self.count = obj.GetReferenceCount()

    def free(self):
        # Python references: this attribute's and getrefcount's own, _ALONE.
        return self.obj.GetReferenceCount() == self.count and sys.getrefcount(self.obj) == _ALONE

    def fill(self, values):
        """Sizes the array to `values` (n values, or (n, k) for k components)
        and copies them in, one block."""
        array, n = self.obj, len(values)
        if array.GetNumberOfTuples() != n:
            array.SetNumberOfTuples(n)
        if n:
            np.frombuffer(array, dtype=self.dtype)[:] = values.ravel()
        array.Modified()


class _Probe:
    __slots__ = ("obj",)


_probe = _Probe()
_probe.obj = object()
# What sys.getrefcount says of an object only an attribute holds.
_ALONE = sys.getrefcount(_probe.obj)
del _probe


def _dtype_of(array):
    size = array.GetDataTypeSize()
    return np.dtype("f%d" % size if array.IsA("vtkDoubleArray") else "i%d" % size)


class OutputReuse:
    """The objects given to one output, kept for the next update."""

    def __init__(self):
        self._kept = {}  # key: a _Kept, or a tuple of them

    def _take(self, key):
        kept = self._kept.get(key)
        if kept is None:
            return None
        if isinstance(kept, tuple):
            return kept if all(k.free() for k in kept) else None
        return kept if kept.free() else None

    def array(self, array_class, values, name):
        """An array_class (vtkDoubleArray, vtkIntArray or vtkIdTypeArray)
        named `name` holding `values` (n values, or an (n, k) array)."""
        values = np.asarray(values)
        kept = self._take(name)
        if kept is None:
            array = array_class()
            array.SetName(name)
            if values.ndim == 2:
                array.SetNumberOfComponents(values.shape[1])
            kept = self._kept[name] = _Kept(array, _dtype_of(array))
            del array
        kept.fill(values)
        return kept.obj

    def value(self, array_class, value, name):
        """An array_class named `name` holding the one value `value` (field data)."""
        kept = self._take(name)
        if kept is None:
            array = array_class()
            array.SetName(name)
            array.SetNumberOfTuples(1)
            kept = self._kept[name] = _Kept(array)
            del array
        kept.obj.SetValue(0, value)
        kept.obj.Modified()
        return kept.obj

    def points(self, coordinates):
        """Double-precision vtkPoints at the (n, 3) `coordinates`."""
        kept = self._take("points")
        if kept is None:
            points = vtkPoints()
            points.SetDataTypeToDouble()
            data = points.GetData()
            kept = self._kept["points"] = (_Kept(points), _Kept(data, _dtype_of(data)))
            del points, data
        kept[1].fill(np.asarray(coordinates).reshape(-1, 3))
        kept[0].obj.Modified()
        return kept[0].obj

    def cells(self, offsets, connectivity):
        """A vtkCellArray of cell i = connectivity[offsets[i]:offsets[i + 1]]."""
        kept = self._take("cells")
        if kept is None:
            cells = vtkCellArray()
            # Its own offsets and connectivity arrays, whatever their type.
            arrays = cells.GetOffsetsArray(), cells.GetConnectivityArray()
            kept = self._kept["cells"] = (_Kept(cells),) + tuple(_Kept(a, _dtype_of(a)) for a in arrays)
            del cells, arrays
        kept[1].fill(np.asarray(offsets))
        kept[2].fill(np.asarray(connectivity))
        kept[0].obj.Modified()
        return kept[0].obj
