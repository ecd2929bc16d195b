<?xml version="1.0" encoding="UTF-8"?>
<!-- The shared-mime-info type of Perigee session files (the .desktop entry's MimeType). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-perigee-session">
    <comment>Perigee session</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="perigee"/>
    <glob pattern="*.perigee"/>
  </mime-type>
</mime-info>
