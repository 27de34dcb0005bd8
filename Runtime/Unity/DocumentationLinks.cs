// The package documentation pages that [HelpURL] attributes open.
namespace RealtimeDestruction
{
    /// <summary>Addresses of the manual pages for the components and assets, shown by the Inspector's help button.</summary>
    static class DocumentationLinks
    {
        // The package is not published yet: the repository address is a placeholder until it is.
        const string k_Manual = "https://github.com/realtime-destruction/com.realtimedestruction.fracture/blob/main/Documentation~/index.md";

        public const string Destructible = k_Manual + "#destructible";
        public const string DestructionMaterial = k_Manual + "#destructionmaterial";
    }
}
