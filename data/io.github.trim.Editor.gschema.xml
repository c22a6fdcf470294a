<?xml version="1.0" encoding="UTF-8"?>
<schemalist gettext-domain="trim">
  <enum id="io.github.trim.Editor.Mode">
    <value nick="wireframe" value="0"/>
    <value nick="depth-cueing" value="1"/>
    <value nick="hidden-line" value="2"/>
    <value nick="flat" value="3"/>
    <value nick="gouraud" value="4"/>
    <value nick="phong" value="5"/>
  </enum>
  <enum id="io.github.trim.Editor.Subdivision">
    <value nick="uniform" value="0"/>
    <value nick="adaptive" value="1"/>
  </enum>
  <schema id="io.github.trim.Editor" path="/io/github/trim/Editor/">
    <key name="mode" enum="io.github.trim.Editor.Mode">
      <default>'gouraud'</default>
      <summary>Drawing mode</summary>
      <description>How the 3D pane draws the surface.</description>
    </key>
    <key name="light-teta" type="d">
      <range min="-180" max="180"/>
      <default>-30</default>
      <summary>Light angle θ</summary>
      <description>Angle of the light from the XZ plane, in degrees.</description>
    </key>
    <key name="light-fi" type="d">
      <range min="-90" max="90"/>
      <default>-15</default>
      <summary>Light angle φ</summary>
      <description>Angle of the light from the XY plane, in degrees.</description>
    </key>
    <key name="light-viewer" type="b">
      <default>false</default>
      <summary>Light fixed to the viewer</summary>
      <description>Give the light position in the viewer's frame instead of the object's.</description>
    </key>
    <key name="surface-colour" type="s">
      <default>'#f0d9a8'</default>
      <summary>Surface colour</summary>
      <description>Colour of the shaded surface, as #rrggbb.</description>
    </key>
    <key name="subdivision" enum="io.github.trim.Editor.Subdivision">
      <default>'adaptive'</default>
      <summary>Grid type</summary>
      <description>Uniform nu × nv grid or adaptive grid from SRT.</description>
    </key>
    <key name="nu" type="i">
      <range min="1" max="300"/>
      <default>20</default>
      <summary>Iso-lines in u</summary>
      <description>Iso-lines in u of the uniform grid.</description>
    </key>
    <key name="nv" type="i">
      <range min="1" max="300"/>
      <default>20</default>
      <summary>Iso-lines in v</summary>
      <description>Iso-lines in v of the uniform grid.</description>
    </key>
    <key name="srt-log" type="d">
      <range min="-5" max="-0.5"/>
      <default>-2.6</default>
      <summary>Surface tolerance</summary>
      <description>log10 of SRT divided by the bounding-box diagonal.</description>
    </key>
    <key name="crt-log" type="d">
      <range min="-4" max="-0.5"/>
      <default>-1.48</default>
      <summary>Curve tolerance</summary>
      <description>log10 of CRT divided by the bounding-box diagonal.</description>
    </key>
    <key name="show-timing" type="b">
      <default>false</default>
      <summary>Show timing</summary>
      <description>Show the time from a change to both panes redrawn.</description>
    </key>
    <key name="snap-grid" type="b">
      <default>false</default>
      <summary>Snap to the grid</summary>
      <description>Points dragged or drawn in the domain snap to the grid iso-lines.</description>
    </key>
    <key name="snap-knots" type="b">
      <default>false</default>
      <summary>Snap to knot lines</summary>
      <description>Points dragged or drawn in the domain snap to the knot lines of the surface.</description>
    </key>
    <key name="snap-border" type="b">
      <default>true</default>
      <summary>Snap to the border</summary>
      <description>Points dragged or drawn in the domain snap to the sides of the unit square.</description>
    </key>
  </schema>
</schemalist>
