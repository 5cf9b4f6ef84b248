"""The scalar and vector properties of vtkSurfaceGeodesicPath with the C++
class's names and defaults, as the methods vtkSetMacro, vtkGetMacro,
vtkBooleanMacro, vtkSetClampMacro and vtkSetVector3Macro would make. One
table, so that the Python filter and the ParaView plugin agree with it."""
from .mesh import INT_MAX, MAX_ITERATIONS

# name: (default, type, (min, max) for clamped values or None)
PROPERTIES = {
    "StartVertex": (-1, int, None),
    "EndVertex": (-1, int, None),
    "StartPoint": ((0.0, 0.0, 0.0), tuple, None),
    "EndPoint": ((0.0, 0.0, 0.0), tuple, None),
    "UseCoordinates": (False, bool, None),
    "ClosedLoop": (False, bool, None),
    "Global": (True, bool, None),
    "MaximumIterations": (10000, int, (0, MAX_ITERATIONS)),
    "ConvergenceTolerance": (0.0, float, (0.0, 1.0)),
    "OutputInitialPath": (False, bool, None),
    "SplitLegs": (False, bool, None),
    "NumberOfThreads": (0, int, (0, INT_MAX)),
    "MergeCoincidentPoints": (True, bool, None),
    "MergeTolerance": (1e-10, float, (0.0, 1.0)),  # geodesic::kDefaultMergeTolerance
    "ShowLengthAnnotation": (True, bool, None),
}


def _setter(name, kind, clamp):
    def set_value(self, *value):
        if kind is tuple:  # SetStartPoint(x, y, z) or SetStartPoint((x, y, z))
            value = tuple(float(c) for c in (value[0] if len(value) == 1 else value))
            if len(value) != 3:
                raise TypeError("Set%s takes 3 coordinates" % name)
        else:
            (value,) = value
            value = kind(value)
            if kind is int and not -2 ** 63 <= value < 2 ** 63:
                # As the C++ class's wrapping does for a vtkIdType argument.
                raise OverflowError("Set%s: %d does not fit in a 64-bit point id" % (name, value))
            if clamp:
                value = min(max(value, clamp[0]), clamp[1])
        if self._values[name] != value:
            self._values[name] = value
            self.Modified()
    return set_value


def define_properties(cls):
    """Adds SetX/GetX (XOn/XOff for booleans, GetXMinValue/GetXMaxValue for
    clamped ones) for every entry of PROPERTIES, and cls._defaults."""
    cls._defaults = {name: default for name, (default, _, _) in PROPERTIES.items()}
    for name, (_, kind, clamp) in PROPERTIES.items():
        setattr(cls, "Set" + name, _setter(name, kind, clamp))
        setattr(cls, "Get" + name, lambda self, name=name: self._values[name])
        if kind is bool:
            setattr(cls, name + "On", lambda self, name=name: getattr(self, "Set" + name)(True))
            setattr(cls, name + "Off", lambda self, name=name: getattr(self, "Set" + name)(False))
        if clamp:
            setattr(cls, "Get%sMinValue" % name, lambda self, low=clamp[0]: low)
            setattr(cls, "Get%sMaxValue" % name, lambda self, high=clamp[1]: high)
    return cls
