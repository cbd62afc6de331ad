// A page that embeds one chapter, as slides do: ?src=<the chapter's address, relative to this page>.
const src = new URLSearchParams(location.search).get('src');
if (src) document.querySelector<HTMLIFrameElement>('#embed')!.src = src;
