<?xml version="1.0" encoding="UTF-8"?>
<gresources>
  <gresource prefix="/io/github/trim/Editor">
    <file preprocess="xml-stripblanks">dedit-window.ui</file>
    <file preprocess="xml-stripblanks">gtk/help-overlay.ui</file>
    <file preprocess="xml-stripblanks">gtk/menus.ui</file>
    <file>dedit.css</file>
  </gresource>
</gresources>
