# zoo_ui: the Qt6 editor library (document, undo commands, viewport, timeline, panels, main window).
# Filled by the editor issue; until then nothing is built here.
