// Placeholder translation unit; the legacy simulation lands here.
namespace drogue::legacy_euler {}
