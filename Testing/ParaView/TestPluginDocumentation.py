"""Checks the plugin's server-manager XML against the VTK filter and the help
pages generated from it (XML_DOCUMENTATION, needs qtxmlpatterns5-dev-tools).

Run as: /usr/bin/python3 TestPluginDocumentation.py SurfaceGeodesicPath.xml
HELP_DIR, with the surfacegeodesics package on PYTHONPATH. HELP_DIR is the
build's Plugin/paraview_help. Checks: the filter has a label, a Filters menu
category, short and long help and a description; every property has its own
documentation; every XML command is a method of vtkSurfaceGeodesicPath; every
option of the filter (a Set/Get pair) is in the XML, except those ParaView
replaces with another property; the generated page exists and carries each
property's documentation, and the Qt help collection (.qch) exists.
"""
import html
import os
import re
import sys
import xml.etree.ElementTree as ET

from surfacegeodesics import vtkSurfaceGeodesicPath
from vtkmodules.vtkCommonExecutionModel import vtkPolyDataAlgorithm

xml_file, help_dir = sys.argv[1], sys.argv[2]
failures = []
PROPERTY_TAGS = ("InputProperty", "IntVectorProperty", "DoubleVectorProperty",
                 "IdTypeVectorProperty", "StringVectorProperty", "ProxyProperty")
# Options of the filter that ParaView sets through another property: the
# Waypoints input port stands for the coordinate list, the repeatable
# WaypointIds property (AddWaypointId) for the id list.
REPLACED = {"Waypoints": "the Waypoints input (port 1)",
            "WaypointIds": "WaypointIds through AddWaypointId/RemoveAllWaypointIds"}


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def words(text):
    return " ".join((text or "").split())


root = ET.parse(xml_file).getroot()
proxy = root.find("./ProxyGroup[@name='filters']/SourceProxy[@name='SurfaceGeodesicPath']")
check(proxy is not None, "the filters group has the SourceProxy SurfaceGeodesicPath")
check(proxy.get("class") == "vtkSurfaceGeodesicPath", "its class is vtkSurfaceGeodesicPath")
check(proxy.get("label") == "Surface Geodesic Path", "its label: %r" % proxy.get("label"))
menu = proxy.find("./Hints/ShowInMenu")
check(menu is not None and menu.get("category") == "Geodesics",
      "ShowInMenu category Geodesics in the Filters menu")
doc = proxy.find("./Documentation")
check(doc is not None and len(words(doc.get("short_help"))) > 20, "short_help")
check(doc is not None and len(words(doc.get("long_help"))) > 40, "long_help")
check(doc is not None and len(words(doc.text)) > 200, "a description")

properties = [e for e in proxy if e.tag in PROPERTY_TAGS]
names = [p.get("name") for p in properties]
print("properties:", ", ".join(names))
commands = set()
for p in properties:
    text = words(p.findtext("Documentation"))
    check(len(text) > 30, "%s has its own documentation: %r" % (p.get("name"), text))
    for attribute in ("command", "clean_command"):
        if p.get(attribute):
            commands.add(p.get(attribute))
for command in sorted(commands):
    check(hasattr(vtkSurfaceGeodesicPath, command),
          "XML command %s is a method of vtkSurfaceGeodesicPath" % command)

# The filter's own options: Set<X> with Get<X>, not inherited.
own = set(dir(vtkSurfaceGeodesicPath)) - set(dir(vtkPolyDataAlgorithm))
options = sorted(m[3:] for m in own if m.startswith("Set") and "Get" + m[3:] in own)
print("filter options:", ", ".join(options))
for option in options:
    if option in REPLACED:
        check(REPLACED[option].split()[0] in names or option in names,
              "%s is exposed as %s" % (option, REPLACED[option]))
    else:
        check("Set" + option in commands, "the filter option %s is in the XML" % option)

# The generated help.
page = os.path.join(help_dir, "filters.SurfaceGeodesicPath.html")
check(os.path.isfile(page), "generated help page %s" % page)
if os.path.isfile(page):
    with open(page, encoding="utf-8") as f:
        text = words(html.unescape(re.sub(r"<[^>]+>", " ", f.read())))
    check(words(doc.get("long_help")) in text, "the page has the long help")
    for p in properties:
        check(p.get("name") in text, "the page lists %s" % p.get("name"))
        first = " ".join(words(p.findtext("Documentation")).split()[:8])
        check(first in text, "the page has the documentation of %s (%r)" % (p.get("name"), first))
qch = os.path.join(help_dir, "SurfaceGeodesics.qch")
check(os.path.isfile(qch) and os.path.getsize(qch) > 1000, "Qt help collection %s" % qch)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
