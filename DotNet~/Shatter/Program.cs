// Entry point of the shatter command-line tool.
using System;

namespace RealtimeDestruction.Shatter
{
    static class Program
    {
        static int Main(string[] args) => ShatterTool.Run(args, Console.Out, Console.Error);
    }
}
