/**
 * The site's root address: sends the reader on to a language's page (`pl/` or `en/`), chosen
 * by chooseLang, with the address's parameters and fragment, so old links keep working.
 * Readers without JavaScript stay, and read the Polish lesson the root holds in <noscript>;
 * the stylesheets are imported here so that copy is styled.
 */
import "katex/dist/katex.min.css?lesson";
import "./styles/base.css";
import "./styles/lesson.css";
import { CHOSEN_LANG_KEY, chooseLang, languagePageUrl, lessonFolder } from "./i18n/lang";
import { rememberedChoice } from "./ui/choice";

const lang = chooseLang(location.search, rememberedChoice(CHOSEN_LANG_KEY), navigator.languages);
location.replace(languagePageUrl(location.href, lessonFolder(lang)));
