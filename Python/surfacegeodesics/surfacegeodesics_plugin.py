"""ParaView Python plugin: registers Surface Geodesic Path for ParaView builds
without the project's C++ plugin (Kitware's binaries), using the pure-Python
filter. It needs only the package importable by that ParaView's Python
(pip install --target, see README.md), then Tools > Manage Plugins > Load
New... on this file, or LoadPlugin(path, ns=globals()) in pvpython.

The proxy has the C++ plugin's name, label, menu, properties, defaults and
help: they are read from its server-manager XML (Plugin/SurfaceGeodesicPath.xml,
shipped in the package), so pvpython scripts are the same for both plugins;
the Python filter has all of them (were a property's command missing from it,
the property would be left out).
"""
import os
import xml.etree.ElementTree as ElementTree

from paraview.util.vtkAlgorithm import smproxy

import surfacegeodesics.vtk_filter

paraview_plugin_name = "SurfaceGeodesicsPython"
paraview_plugin_version = surfacegeodesics.__version__

_XML = os.path.join(os.path.dirname(surfacegeodesics.__file__), "SurfaceGeodesicPath.xml")


def _proxy_definition():
    """(attributes, XML of each child) of the C++ plugin's filter proxy, less
    what the Python filter does not have: properties whose command it lacks
    (none now; were the default-point information missing, Start and End
    Point would default to the corners of the input's bounds) and panel
    entries that name them."""
    proxy = ElementTree.parse(_XML).getroot().find("ProxyGroup/SourceProxy")
    python_filter = surfacegeodesics.vtk_filter.vtkSurfaceGeodesicPath
    dropped = set()
    for child in list(proxy):
        command = child.get("command")
        if child.tag.endswith("Property") and command and command != "SetInputConnection" \
                and not hasattr(python_filter, command):
            dropped.add(child.get("name"))
            proxy.remove(child)
    for parent in proxy.iter():
        for child in list(parent):
            names = {ref.get("name") for ref in child.iter("Property")}
            if child.tag.endswith("Domain") and names & dropped:
                # Without the far-apart default points, Start and End Point
                # default to the corners of the input's bounds.
                parent.insert(list(parent).index(child), ElementTree.fromstring(
                    '<BoundsDomain name="range" mode="normal" default_mode="%s">'
                    '<RequiredProperties><Property name="Input" function="Input" />'
                    '</RequiredProperties></BoundsDomain>'
                    % ("max" if parent.get("name") == "EndPoint" else "min")))
                parent.remove(child)
            elif child.tag == "Property" and child.get("name") in dropped:
                parent.remove(child)
    children = [ElementTree.tostring(child, encoding="unicode") for child in proxy]
    return proxy.attrib, children


_attributes, _children = _proxy_definition()


class SurfaceGeodesicPath(surfacegeodesics.vtk_filter.vtkSurfaceGeodesicPath):
    """The pure-Python vtkSurfaceGeodesicPath, as a ParaView filter."""


# smproxy nests the class's raw property XML (its _pvsm_property_xmls).
SurfaceGeodesicPath._pvsm_property_xmls = _children
SurfaceGeodesicPath = smproxy.filter(name=_attributes["name"], label=_attributes["label"],
                                     support_reload=False)(SurfaceGeodesicPath)
