// Shared test helpers live in this folder; this file keeps the library non-empty.
namespace shade::test {
int support_library_anchor = 0;
}
