#pragma once
// What a wizard or panel needs from the studio: the document it edits, the
// settings, the log. The main window owns them; tests build their own.

namespace headscan::studio {

class Document;
class Log;
class StudioSettings;

struct StudioContext {
  Document* document = nullptr;
  StudioSettings* settings = nullptr;
  Log* log = nullptr;
};

}  // namespace headscan::studio
