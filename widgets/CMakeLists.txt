# Qt/VTK views and panels (headscan studio); filled by the studio issue.
