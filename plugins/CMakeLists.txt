# Plugin API and built-in plugins arrive with the files/export issue; the folder holds their place.
