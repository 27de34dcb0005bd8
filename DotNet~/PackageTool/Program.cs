// Entry point of the package tool: `metas` writes missing .meta files, `check` reports problems with them.
using System;
using System.Collections.Generic;
using System.IO;

namespace RealtimeDestruction.PackageTool
{
    static class Program
    {
        const string k_Usage =
            "usage: dotnet run --project DotNet~/PackageTool -- <command> [--root <package root>]\n" +
            "  metas   write a .meta (fresh GUID, matching importer) for every imported file and folder that lacks one\n" +
            "  check   list missing, orphan, misplaced, malformed and duplicate .meta files; exit code 1 if any\n" +
            "The package root defaults to the nearest folder at or above the current one holding package.json.";

        static int Main(string[] args)
        {
            if (args.Length == 0 || args[0] == "-h" || args[0] == "--help")
            {
                Console.WriteLine(k_Usage);
                return args.Length == 0 ? 2 : 0;
            }

            string root = null;
            for (int i = 1; i < args.Length; i++)
            {
                if (args[i] == "--root" && i + 1 < args.Length)
                {
                    root = Path.GetFullPath(args[++i]);
                }
                else
                {
                    Console.Error.WriteLine("unknown argument: " + args[i]);
                    Console.Error.WriteLine(k_Usage);
                    return 2;
                }
            }
            root = root ?? UnityMetaFiles.FindPackageRoot(Directory.GetCurrentDirectory());
            if (root == null || !File.Exists(Path.Combine(root, "package.json")))
            {
                Console.Error.WriteLine("no package.json found at or above " + (root ?? Directory.GetCurrentDirectory()));
                return 2;
            }

            switch (args[0])
            {
                case "metas":
                    return WriteMetas(root);
                case "check":
                    return CheckMetas(root);
                default:
                    Console.Error.WriteLine("unknown command: " + args[0]);
                    Console.Error.WriteLine(k_Usage);
                    return 2;
            }
        }

        static int WriteMetas(string root)
        {
            List<string> written = UnityMetaFiles.WriteMissing(root);
            foreach (string meta in written)
            {
                Console.WriteLine("created " + meta);
            }
            Console.WriteLine(written.Count + " .meta file(s) created under " + root);
            // Writing only fills gaps; report whatever else is wrong so it is not mistaken for success.
            return CheckMetas(root);
        }

        static int CheckMetas(string root)
        {
            List<MetaProblem> problems = UnityMetaFiles.Check(root);
            foreach (MetaProblem problem in problems)
            {
                Console.WriteLine(problem.ToString());
            }
            Console.WriteLine(problems.Count == 0 ? "metas ok" : problems.Count + " .meta problem(s)");
            return problems.Count == 0 ? 0 : 1;
        }
    }
}
