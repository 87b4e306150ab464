/* Test-only stand-in for Windows 10's bcryptprimitives.dll under Wine 8, which lacks it.
 *
 * Rust's standard library (since 1.78) imports ProcessPrng from bcryptprimitives.dll for its
 * random numbers (the seeds of HashMap); Windows 10 and later have it. Wine 8 does not, so a
 * DLL importing it does not load there. This DLL, placed beside the test executables, exports
 * ProcessPrng on top of RtlGenRandom (advapi32's SystemFunction036), which Wine has.
 *
 * It is built by tests/win64/run.sh for the tests under Wine only and never goes into an FMU:
 * on Windows the system's own bcryptprimitives.dll is used.
 */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length); /* RtlGenRandom */

__declspec(dllexport) BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    while (length > 0) {
        ULONG chunk = length > 0x40000000u ? 0x40000000u : (ULONG)length;
        if (!SystemFunction036(data, chunk)) return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE; /* as Windows' ProcessPrng, which always succeeds */
}
