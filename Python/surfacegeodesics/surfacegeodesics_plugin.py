"""ParaView Python plugin: registers Surface Geodesic Path for ParaView builds
without the project's C++ plugin (Kitware's binaries), using the pure-Python
filter. It needs only the package importable by that ParaView's Python
(pip install --target, see README.md), then Tools > Manage Plugins > Load
New... on this file, or LoadPlugin(path, ns=globals()) in pvpython.

The proxy has the C++ plugin's name, label, menu, properties, defaults and
help: they are read from its server-manager XML (Plugin/SurfaceGeodesicPath.xml,
shipped in the package), so pvpython scripts are the same for both plugins.
"""
import os
import xml.etree.ElementTree as ElementTree

from paraview.util.vtkAlgorithm import smproxy

import surfacegeodesics.vtk_filter

paraview_plugin_name = "SurfaceGeodesicsPython"
paraview_plugin_version = surfacegeodesics.__version__

_XML = os.path.join(os.path.dirname(surfacegeodesics.__file__), "SurfaceGeodesicPath.xml")


def _proxy_definition():
    """(attributes, XML of each child) of the C++ plugin's filter proxy."""
    proxy = ElementTree.parse(_XML).getroot().find("ProxyGroup/SourceProxy")
    children = [ElementTree.tostring(child, encoding="unicode") for child in proxy]
    return proxy.attrib, children


_attributes, _children = _proxy_definition()


class SurfaceGeodesicPath(surfacegeodesics.vtk_filter.vtkSurfaceGeodesicPath):
    """The pure-Python vtkSurfaceGeodesicPath, as a ParaView filter."""


# smproxy nests the class's raw property XML (its _pvsm_property_xmls).
SurfaceGeodesicPath._pvsm_property_xmls = _children
SurfaceGeodesicPath = smproxy.filter(name=_attributes["name"], label=_attributes["label"],
                                     support_reload=False)(SurfaceGeodesicPath)
